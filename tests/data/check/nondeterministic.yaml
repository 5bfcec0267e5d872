# yaml-language-server: $schema=../../../docs/spec.schema.json
# Two moves from room 1 with the same action.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [1, go, 1]]
environment:
  states: [x]
task:
  reach: [2]
