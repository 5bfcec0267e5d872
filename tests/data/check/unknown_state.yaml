# yaml-language-server: $schema=../../../docs/spec.schema.json
# A transition into a state that is not declared.
agent:
  states: [1, 2]
  transitions: [[1, go, 3]]
environment:
  states: [x]
task:
  reach: [2]
