# The environment moves once (a -> b) and is then stuck; the goal, room 3, is out of reach.
name: stuck-environment
agent:
  states: [1, 2, 3]
  adjacency: {1: [2], 2: [1]}
environment:
  states: [a, b]
  initial: [a]
  transitions:
    - [a, go, b]
  silent: null
task:
  reach: [3]
