# yaml-language-server: $schema=../../docs/spec.schema.json
name: robot-and-obstacle
description: A robot crosses a walled map to G while an obstacle that must move every turn roams the same map, never onto G nor the robot's dock S.
agent:
  grid: &map |
    ##########
    #S...#...#
    #.##.#.#.#
    #....#.#G#
    #.##...#.#
    #........#
    ##########
  initial: [S]
environment:
  grid: {map: *map, avoid: [G, S]}
  silent: null              # the obstacle never waits
task:
  reach: [G]
