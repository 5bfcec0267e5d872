# The environment moves once and is then stuck; room 3 has no way out.
agent:
  states: [1, 2, 3]
  adjacency: {1: [2], 2: [1, 3]}
environment:
  states: [a, b]
  initial: [a]
  transitions:
    - [a, go, b]
  silent: null
task:
  reach: [3]
adversary: {class: sl, k: 2}
