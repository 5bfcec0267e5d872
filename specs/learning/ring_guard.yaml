# yaml-language-server: $schema=../../docs/spec.schema.json
name: ring-guard
description: >
  A robot on a ring of 8 cells must reach the cell opposite its start while a guard walks the
  ring; the robot may not enter the guard's cell. The guard must move every turn and never steps straight
  back: a rule about its positions that is SL-3 and not SL-2.
agent:
  states: [a0, a1, a2, a3, a4, a5, a6, a7]
  initial: [a0]
  blocks: {a0: [r0], a1: [r1], a2: [r2], a3: [r3], a4: [r4], a5: [r5], a6: [r6], a7: [r7]}   # a robot's cell
  transitions:                 # cw / ccw to a neighbouring cell
    - {from: a0, action: cw, to: a1, uses: [r1]}
    - {from: a0, action: ccw, to: a7, uses: [r7]}
    - {from: a1, action: cw, to: a2, uses: [r2]}
    - {from: a1, action: ccw, to: a0, uses: [r0]}
    - {from: a2, action: cw, to: a3, uses: [r3]}
    - {from: a2, action: ccw, to: a1, uses: [r1]}
    - {from: a3, action: cw, to: a4, uses: [r4]}
    - {from: a3, action: ccw, to: a2, uses: [r2]}
    - {from: a4, action: cw, to: a5, uses: [r5]}
    - {from: a4, action: ccw, to: a3, uses: [r3]}
    - {from: a5, action: cw, to: a6, uses: [r6]}
    - {from: a5, action: ccw, to: a4, uses: [r4]}
    - {from: a6, action: cw, to: a7, uses: [r7]}
    - {from: a6, action: ccw, to: a5, uses: [r5]}
    - {from: a7, action: cw, to: a0, uses: [r0]}
    - {from: a7, action: ccw, to: a6, uses: [r6]}
environment:                   # the physical guard: from a cell to either neighbour
  states: [g0, g1, g2, g3, g4, g5, g6, g7]
  initial: [g2, g3, g4, g5, g6]
  blocks: {g0: [r0], g1: [r1], g2: [r2], g3: [r3], g4: [r4], g5: [r5], g6: [r6], g7: [r7]}
  transitions:
    - {from: g0, action: to1, to: g1}
    - {from: g0, action: to7, to: g7}
    - {from: g1, action: to2, to: g2}
    - {from: g1, action: to0, to: g0}
    - {from: g2, action: to3, to: g3}
    - {from: g2, action: to1, to: g1}
    - {from: g3, action: to4, to: g4}
    - {from: g3, action: to2, to: g2}
    - {from: g4, action: to5, to: g5}
    - {from: g4, action: to3, to: g3}
    - {from: g5, action: to6, to: g6}
    - {from: g5, action: to4, to: g4}
    - {from: g6, action: to7, to: g7}
    - {from: g6, action: to5, to: g5}
    - {from: g7, action: to0, to: g0}
    - {from: g7, action: to6, to: g6}
  silent: null                 # the guard never stands still
interaction:
  resources: true              # the robot may not enter the guard's cell
task:
  visit_all: [a0, a3, a6]
adversary:
  class: sl
  k: 3
  reads: states                # its words are the cells it enters
  forbidden:                   # the true rule: never x y x (straight back)
    - [g0, g1, g0]
    - [g1, g0, g1]
    - [g1, g2, g1]
    - [g2, g1, g2]
    - [g2, g3, g2]
    - [g3, g2, g3]
    - [g3, g4, g3]
    - [g4, g3, g4]
    - [g4, g5, g4]
    - [g5, g4, g5]
    - [g5, g6, g5]
    - [g6, g5, g6]
    - [g6, g7, g6]
    - [g7, g6, g7]
    - [g7, g0, g7]
    - [g0, g7, g0]
