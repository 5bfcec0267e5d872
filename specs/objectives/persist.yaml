# yaml-language-server: $schema=../../docs/spec.schema.json
name: persist-in-room-3
description: >
  Eventually stay in room 3 forever (co-Büchi). The agent may wait in room 3 only; the
  environment may shut door b, the only way in. Winning set by hand in docs/objectives.md.
agent:
  states: [1, 2, 3]
  links:
    a: [1, 2]
    b: [2, 3]
  transitions:
    - [3, wait, 3]
environment:
  states: [open, shut]
  blocks:
    open: []
    shut: [b]
  transitions:
    - [open, close, shut]
    - [shut, reopen, open]
task:
  persist: [3]
