agent:
  states: [1, 2]
  transitions:
    - {from: 1, action: go, to: 2}
    - {from: 2, action: back, to: 1}
environment:
  states: [x, y]
  transitions:
    - [x, flip, y]
    - [y, flip, x]
task:
  reach: [2]
