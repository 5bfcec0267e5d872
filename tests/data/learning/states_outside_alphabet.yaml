# The adversary reads states, but its declared alphabet leaves out a state it enters.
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
  alphabet: [y]

