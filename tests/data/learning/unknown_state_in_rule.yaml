# The adversary reads the states it enters; the rule names a state it does not have.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x], [y, a, y]]
task:
  reach: [2]
adversary:
  class: sl
  k: 2
  reads: states
  forbidden: [[x, z]]
