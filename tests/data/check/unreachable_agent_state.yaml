# yaml-language-server: $schema=../../../docs/spec.schema.json
# Room 3 has no way in from the initial room.
agent:
  states: [1, 2, 3]
  initial: [1]
  transitions: [[1, go, 2], [2, back, 1], [3, back, 1]]
environment:
  states: [x]
task:
  reach: [2]
adversary: {class: sl, k: 1}
