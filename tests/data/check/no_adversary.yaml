# yaml-language-server: $schema=../../../docs/spec.schema.json
# No adversary class: check reports the smallest k that would fit.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x]]
task:
  reach: [2]
