# yaml-language-server: $schema=../../../docs/spec.schema.json
name: door-robot-blocked
description: >
  The case study of Fu et al.: a robot must visit all four rooms of a triangular apartment while
  an adversary keeps two doors closed and moves them under the Opposite rule.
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
  environment_blocked:            # the adversary cannot close door e while the robot is in room 4
    - {agent: 4, environment: ad, actions: [ae]}
  resources: true                # a closed door blocks the agent's moves through it
task:
  visit_all: [1, 2, 3, 4]        # the starting room counts as visited
adversary:
  class: sl
  k: 2
