# yaml-language-server: $schema=../../../docs/spec.schema.json
# The environment starts in x and never gets to z.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y, z]
  initial: [x]
  transitions: [[x, flip, y], [y, flip, x], [z, flip, x]]
task:
  reach: [2]
adversary: {class: sl, k: 1}
