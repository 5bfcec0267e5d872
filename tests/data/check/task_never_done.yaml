# yaml-language-server: $schema=../../../docs/spec.schema.json
# The final task state can only be entered from itself.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x]
task:
  fsa:
    states: [start, done]
    initial: [start]
    final: [done]
    reads: states
    missing: stay
    transitions: [[done, 2, done]]
adversary: {class: sl, k: 1}
