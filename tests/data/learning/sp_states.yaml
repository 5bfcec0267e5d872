# An SP-2 rule learned from positions: after y it never returns to x.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x], [y, a, y]]
task:
  reach: [2]
adversary:
  class: sp
  k: 2
  reads: states
  forbidden: [[y, x]]
