# yaml-language-server: $schema=../../docs/spec.schema.json
name: keeper-patrol
description: >
  Patrol rooms 1 and 4 forever (generalized Büchi), in the door robot's apartment with the SP-2
  keeper of sp_doors.yaml (learned).
agent:                         # the door robot's apartment (specs/door_robot)
  states: [1, 2, 3, 4]
  initial: all
  links: {a: [1, 2], b: [1, 3], c: [2, 3], d: [3, 4], e: [1, 4], f: [2, 4]}
environment:                   # the physical door keeper: one door closed, and it may close any
  states: [a, b, c, d, e, f]     # the closed door
  initial: all
  blocks: by-name
  transitions:                 # close_x: open the closed door, close x (x may be the same door)
    - [a, close_a, a]
    - [a, close_b, b]
    - [a, close_c, c]
    - [a, close_d, d]
    - [a, close_e, e]
    - [a, close_f, f]
    - [b, close_a, a]
    - [b, close_b, b]
    - [b, close_c, c]
    - [b, close_d, d]
    - [b, close_e, e]
    - [b, close_f, f]
    - [c, close_a, a]
    - [c, close_b, b]
    - [c, close_c, c]
    - [c, close_d, d]
    - [c, close_e, e]
    - [c, close_f, f]
    - [d, close_a, a]
    - [d, close_b, b]
    - [d, close_c, c]
    - [d, close_d, d]
    - [d, close_e, e]
    - [d, close_f, f]
    - [e, close_a, a]
    - [e, close_b, b]
    - [e, close_c, c]
    - [e, close_d, d]
    - [e, close_e, e]
    - [e, close_f, f]
    - [f, close_a, a]
    - [f, close_b, b]
    - [f, close_c, c]
    - [f, close_d, d]
    - [f, close_e, e]
    - [f, close_f, f]
  silent: epsilon
interaction:
  resources: true
task:
  patrol: [1, 4]
adversary:
  class: sp
  k: 2
  forbidden:                   # the true rule: these never occur in this order
    - [close_a, close_b]
    - [close_c, close_d]
