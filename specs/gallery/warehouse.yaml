# yaml-language-server: $schema=../../docs/spec.schema.json
name: warehouse
description: A robot picks from shelves A, B, C in that order; a forklift drives the cross aisle and blocks it, so the robot may have to go round by the far end of the racks.
agent:
  grid: |                    # '#' racks and walls; A, B, C shelves to visit; S the dock
    ############
    #A...B.....#
    #.##.#.###.#
    #..........#
    #.##.#.###.#
    #S...C.....#
    ############
  initial: [S]
environment:                 # the forklift: the cross aisle only, one cell a turn, or it waits
  grid: |
    ############
    ############
    ############
    #........###
    ############
    ############
    ############
  silent: wait
task:
  visit_in_order: [A, B, C]
