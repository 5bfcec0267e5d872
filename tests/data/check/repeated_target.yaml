# Room 2 is listed twice: the targets of reach are a set.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, flip, y], [y, flip, x]]
task:
  reach: [2, 2]
adversary: {class: sl, k: 1}
