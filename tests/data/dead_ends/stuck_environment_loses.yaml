# The same game as stuck_environment.yaml, with a stuck environment counted as a loss.
name: stuck-environment-loses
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
  dead_ends: agent-loses
