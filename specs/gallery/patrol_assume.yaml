# yaml-language-server: $schema=../../docs/spec.schema.json
name: patrol-if-the-obstacle-keeps-moving
description: >
  GR(1): the robot patrols the corners A and B of a ring corridor while an obstacle roams it.
  The obstacle could park on A for ever, and then no patrol exists; the assumption says it
  behaves: it returns to its dock H infinitely often. Under it the robot wins: it waits beside a
  corner until the obstacle leaves.
agent:
  grid:
    map: &map |
      #########
      #A.....B#
      #.##.##.#
      #...H...#
      #########
    stay: true
  initial: [H]
environment:
  grid: {map: *map}
  silent: wait
  initial: [r1c4]
task:
  patrol: [A, B]
  assume: [H]
