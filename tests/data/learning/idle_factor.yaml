# A forbidden factor the environment can never complete: check warns that it has no effect.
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
  forbidden: [[b, b], [a, b]]
