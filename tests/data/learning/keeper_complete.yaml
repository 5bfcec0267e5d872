# yaml-language-server: $schema=../../../docs/spec.schema.json
# The door keeper of specs/learning/keeper_avoid.yaml written with moves: complete: it cannot
# close the door that is already closed, a move the SP-2 rule need not explain.
name: keeper-complete
agent:
  states: [1, 2, 3, 4]
  initial: all
  links: {a: [1, 2], b: [1, 3], c: [2, 3], d: [3, 4], e: [1, 4], f: [2, 4]}
environment:
  states: [a, b, c, d, e, f]
  initial: all
  blocks: by-name
  moves: complete
  silent: epsilon
interaction:
  resources: true
task:
  avoid: [4]
adversary:
  class: sp
  k: 2
  forbidden:
    - [a, b]
    - [c, d]
