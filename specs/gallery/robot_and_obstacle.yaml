# yaml-language-server: $schema=../../docs/spec.schema.json
name: robot-and-obstacle
description: A robot crosses a walled map to G while an obstacle that may wait roams the same map, never onto G.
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
  grid: {map: *map, avoid: [G]}
  silent: wait
task:
  reach: [G]
