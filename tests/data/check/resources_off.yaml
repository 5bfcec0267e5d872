# With resources off, the door the environment closes blocks nothing.
agent:
  states: [1, 2]
  links: {door: [1, 2]}
environment:
  states: [open, closed]
  blocks: {closed: [door]}
  transitions:
    - [open, shut, closed]
    - [closed, unshut, open]
interaction:
  resources: false
task:
  reach: [2]
adversary: {class: sl, k: 2}
