# yaml-language-server: $schema=../../docs/spec.schema.json
name: patrol-two-rooms
description: >
  Patrol rooms 1 and 2 forever (generalized Büchi). Room 3 is a dead end behind door b, which
  the environment may shut and keep shut; the agent may wait only in room 3. The winning set
  is computed by hand in docs/objectives.md.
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
  patrol: [1, 2]
