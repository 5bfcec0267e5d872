# yaml-language-server: $schema=../../../docs/spec.schema.json
# Golden export spec: three rooms in a row, two doors; the environment must close one door at
# every turn (no silent action), so the agent wins from room 1 exactly when door a is open.
name: corridor
agent:
  states: [1, 2, 3]
  initial: [1]
  links: {a: [1, 2], b: [2, 3]}
environment:
  states: [a, b]
  blocks: {a: [a], b: [b]}
  transitions:
    - [a, close-b, b]
    - [b, close-a, a]
  silent: null
task:
  reach: [3]
