# The environment's state y blocks resource "key", which no agent move uses.
agent:
  states: [1, 2]
  transitions:
    - {from: 1, action: go, to: 2, uses: [door]}
    - {from: 2, action: back, to: 1}
    - [1, wait, 1]
environment:
  states: [x, y]
  blocks: {x: [door], y: [key]}
  transitions:
    - [x, flip, y]
    - [y, flip, x]
task:
  reach: [2]
adversary: {class: sl, k: 1}
