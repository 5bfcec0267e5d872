# yaml-language-server: $schema=../../../docs/spec.schema.json
# A misspelt field.
agent:
  states: [1, 2]
  intial: [1]
  transitions: [[1, go, 2]]
environment:
  states: [x]
task:
  reach: [2]
