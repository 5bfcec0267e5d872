# yaml-language-server: $schema=../../docs/spec.schema.json
name: ltlf-tour
description: >
  The door-robot apartment under the Opposite adversary with an LTLf task: visit rooms 4 and 1
  and never enter room 2. The minimal DFA has 5 states (docs/objectives.md).
agent:
  states: [1, 2, 3, 4]          # rooms
  initial: all
  links:                         # doors: moving between the two rooms uses the door,
    a: [1, 2]                    # and the move is named by the room entered
    b: [1, 3]
    c: [2, 3]
    d: [3, 4]
    e: [1, 4]
    f: [2, 4]
environment:
  states: [ad, ae, af, bf, ce, ef]   # the pair of closed doors
  initial: all
  blocks: by-name                # state "ad" keeps doors a and d closed
  moves: swap-one                # open one closed door, close one other; named by the new pair
  silent: epsilon                # or leave the doors as they are
interaction:
  resources: true                # a closed door blocks the agent's moves through it
task:
  ltlf: "F at_4 & F at_1 & G !at_2"   # visit rooms 4 and 1, never room 2
adversary:
  class: sl
  k: 2
