# yaml-language-server: $schema=../../docs/sweep.schema.json
name: paper-comparison
description: >
  The comparison of Sec. VI-B of Fu et al.: the door-robot Opposite game, 300 games per session,
  the learning, the non-learning and the all-knowing agent, over seeds 0 to 99.
specs: ../door_robot/opposite.yaml
seeds: {first: 0, count: 100}
agents: [learning, no-learning, full-knowledge]
adversaries: optimal
games: 300
