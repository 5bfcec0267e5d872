# yaml-language-server: $schema=../../../docs/spec.schema.json
# Task state "lost" has no transition into it.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x]
task:
  fsa:
    states: [start, done, lost]
    initial: [start]
    final: [done]
    reads: states
    missing: stay
    transitions: [[start, 2, done], [lost, 1, start]]
adversary: {class: sl, k: 1}
