# The door game with an adversary that closes doors a and d and can never move again.
name: stuck-doors
agent:
  states: [1, 2, 3, 4]
  links: {a: [1, 2], b: [1, 3], c: [2, 3], d: [3, 4], e: [1, 4], f: [2, 4]}
environment:
  states: [ad]
  blocks: by-name
  silent: null
task:
  visit_all: [1, 2, 3, 4]
