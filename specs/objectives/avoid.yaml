# yaml-language-server: $schema=../../docs/spec.schema.json
name: avoid-forced
description: >
  Never enter room 3 (safety). The agent may wait in room 1; in room 2 it must move, and when
  the environment has shut door a, its only move is into room 3: the unsafe room is reachable
  only through that environment move. Winning set by hand in docs/objectives.md.
agent:
  states: [1, 2, 3]
  links:
    a: [1, 2]
    b: [2, 3]
  transitions:
    - [1, wait, 1]
environment:
  states: [open, shut]
  blocks:
    open: []
    shut: [a]
  transitions:
    - [open, close, shut]
    - [shut, reopen, open]
task:
  avoid: [3]
