# yaml-language-server: $schema=../../docs/sweep.schema.json
name: door-games-by-adversary
description: >
  The three door-robot games against each adversary policy and two SL classes of hypothesis
  (k = 2, the paper's, and k = 3), 20 seeds, 100 games per session.
specs: ../door_robot/*.yaml
seeds: {first: 0, count: 20}
agents: [learning, no-learning, full-knowledge]
adversaries: [optimal, random, static]
k: [2, 3]
games: 100
