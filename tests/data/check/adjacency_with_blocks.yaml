# The agent moves by adjacency (no resource), so the environment's blocks cannot stop it.
agent:
  states: [1, 2]
  adjacency: {1: [2], 2: [1]}
environment:
  states: [x, y]
  blocks: {x: ["2"]}
  transitions:
    - [x, flip, y]
    - [y, flip, x]
task:
  reach: [2]
adversary: {class: sl, k: 1}
