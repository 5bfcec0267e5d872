# A tsl factor with a symbol off the tier.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x], [y, a, y]]
task:
  reach: [2]
adversary:
  class: tsl
  k: 2
  tier: [a]
  forbidden: [[a, b]]
