# yaml-language-server: $schema=../../../docs/spec.schema.json
# The declared alphabet leaves out an action the environment takes.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x]]
task:
  reach: [2]
adversary: {class: sl, k: 2, alphabet: [a]}
