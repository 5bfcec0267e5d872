# yaml-language-server: $schema=../../../docs/spec.schema.json
# Clean: every state reachable, SL_1 declared and smallest, every start winning.
name: clean
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, flip, y], [y, flip, x]]
task:
  reach: [2]
adversary: {class: sl, k: 1}
