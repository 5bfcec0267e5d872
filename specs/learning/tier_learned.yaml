# yaml-language-server: $schema=../../docs/spec.schema.json
# A keeper whose rule is tier-based and which does not hinder the agent: it never closes the
# same one of doors a and b twice running, however often it closes c in between (c is free).
agent:
  states: [1, 2, 3, 4, 5, 6, 7, 8]
  initial: [1]
  transitions: [[1, go, 2], [2, go, 3], [3, go, 4], [4, go, 5], [5, go, 6], [6, go, 7], [7, go, 8], [8, stay, 8]]
environment:
  states: [a, b, c]
  transitions: [[a, close_a, a], [a, close_b, b], [a, close_c, c], [b, close_a, a], [b, close_b, b],
                [b, close_c, c], [c, close_a, a], [c, close_b, b], [c, close_c, c]]
task:
  reach: [8]
adversary:
  class: tsl
  k: 2
  forbidden: [[close_a, close_a], [close_b, close_b]]
