# yaml-language-server: $schema=../../../docs/spec.schema.json
# A Strictly Piecewise adversary: declared, but only SL is decided by gisynth check.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x]]
task:
  reach: [2]
adversary: {class: sp, k: 2}
