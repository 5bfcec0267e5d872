# yaml-language-server: $schema=../../docs/spec.schema.json
# Made from gisynth.families.grid_spec(4, obstacles=1, task="reach"): the obstacle's rule added,
# its moves no longer blocked by the agent, two starts, and the task to visit both corners.
name: grid-obstacle
description: >
  An agent on a 4x4 grid must visit the top-right and the bottom-left corner while an obstacle
  moves through the cells, blocking the one it is on. The obstacle moves every turn, and it
  never steps straight back: a rule about the cells it enters, SL-3 and not SL-2.
agent:
  states: [r0c0, r0c1, r0c2, r0c3, r1c0, r1c1, r1c2, r1c3, r2c0, r2c1, r2c2, r2c3, r3c0, r3c1, r3c2, r3c3]
  initial: [r0c0, r3c3]
  blocks: {r0c0: [r0c0], r0c1: [r0c1], r0c2: [r0c2], r0c3: [r0c3], r1c0: [r1c0], r1c1: [r1c1], r1c2: [r1c2], r1c3: [r1c3], r2c0: [r2c0], r2c1: [r2c1], r2c2: [r2c2], r2c3: [r2c3], r3c0: [r3c0], r3c1: [r3c1], r3c2: [
    r3c2], r3c3: [r3c3]}
  transitions:
    - {action: S, from: r0c0, to: r1c0, uses: [r1c0]}
    - {action: E, from: r0c0, to: r0c1, uses: [r0c1]}
    - {action: S, from: r0c1, to: r1c1, uses: [r1c1]}
    - {action: E, from: r0c1, to: r0c2, uses: [r0c2]}
    - {action: W, from: r0c1, to: r0c0, uses: [r0c0]}
    - {action: S, from: r0c2, to: r1c2, uses: [r1c2]}
    - {action: E, from: r0c2, to: r0c3, uses: [r0c3]}
    - {action: W, from: r0c2, to: r0c1, uses: [r0c1]}
    - {action: S, from: r0c3, to: r1c3, uses: [r1c3]}
    - {action: W, from: r0c3, to: r0c2, uses: [r0c2]}
    - {action: N, from: r1c0, to: r0c0, uses: [r0c0]}
    - {action: S, from: r1c0, to: r2c0, uses: [r2c0]}
    - {action: E, from: r1c0, to: r1c1, uses: [r1c1]}
    - {action: N, from: r1c1, to: r0c1, uses: [r0c1]}
    - {action: S, from: r1c1, to: r2c1, uses: [r2c1]}
    - {action: E, from: r1c1, to: r1c2, uses: [r1c2]}
    - {action: W, from: r1c1, to: r1c0, uses: [r1c0]}
    - {action: N, from: r1c2, to: r0c2, uses: [r0c2]}
    - {action: S, from: r1c2, to: r2c2, uses: [r2c2]}
    - {action: E, from: r1c2, to: r1c3, uses: [r1c3]}
    - {action: W, from: r1c2, to: r1c1, uses: [r1c1]}
    - {action: N, from: r1c3, to: r0c3, uses: [r0c3]}
    - {action: S, from: r1c3, to: r2c3, uses: [r2c3]}
    - {action: W, from: r1c3, to: r1c2, uses: [r1c2]}
    - {action: N, from: r2c0, to: r1c0, uses: [r1c0]}
    - {action: S, from: r2c0, to: r3c0, uses: [r3c0]}
    - {action: E, from: r2c0, to: r2c1, uses: [r2c1]}
    - {action: N, from: r2c1, to: r1c1, uses: [r1c1]}
    - {action: S, from: r2c1, to: r3c1, uses: [r3c1]}
    - {action: E, from: r2c1, to: r2c2, uses: [r2c2]}
    - {action: W, from: r2c1, to: r2c0, uses: [r2c0]}
    - {action: N, from: r2c2, to: r1c2, uses: [r1c2]}
    - {action: S, from: r2c2, to: r3c2, uses: [r3c2]}
    - {action: E, from: r2c2, to: r2c3, uses: [r2c3]}
    - {action: W, from: r2c2, to: r2c1, uses: [r2c1]}
    - {action: N, from: r2c3, to: r1c3, uses: [r1c3]}
    - {action: S, from: r2c3, to: r3c3, uses: [r3c3]}
    - {action: W, from: r2c3, to: r2c2, uses: [r2c2]}
    - {action: N, from: r3c0, to: r2c0, uses: [r2c0]}
    - {action: E, from: r3c0, to: r3c1, uses: [r3c1]}
    - {action: N, from: r3c1, to: r2c1, uses: [r2c1]}
    - {action: E, from: r3c1, to: r3c2, uses: [r3c2]}
    - {action: W, from: r3c1, to: r3c0, uses: [r3c0]}
    - {action: N, from: r3c2, to: r2c2, uses: [r2c2]}
    - {action: E, from: r3c2, to: r3c3, uses: [r3c3]}
    - {action: W, from: r3c2, to: r3c1, uses: [r3c1]}
    - {action: N, from: r3c3, to: r2c3, uses: [r2c3]}
    - {action: W, from: r3c3, to: r3c2, uses: [r3c2]}
environment:                   # the physical obstacle: to any neighbouring cell
  states: [r0c0, r0c1, r0c2, r1c0, r1c1, r1c2, r1c3, r2c0, r2c1, r2c2, r2c3, r3c1, r3c2, r3c3]
  initial: all
  blocks: {r0c0: [r0c0], r0c1: [r0c1], r0c2: [r0c2], r1c0: [r1c0], r1c1: [r1c1], r1c2: [r1c2], r1c3: [r1c3], r2c0: [r2c0], r2c1: [r2c1], r2c2: [r2c2], r2c3: [r2c3], r3c1: [r3c1], r3c2: [r3c2], r3c3: [r3c3]}
  transitions:
    - {action: o1S, from: r0c0, to: r1c0}
    - {action: o1E, from: r0c0, to: r0c1}
    - {action: o1S, from: r0c1, to: r1c1}
    - {action: o1E, from: r0c1, to: r0c2}
    - {action: o1W, from: r0c1, to: r0c0}
    - {action: o1S, from: r0c2, to: r1c2}
    - {action: o1W, from: r0c2, to: r0c1}
    - {action: o1N, from: r1c0, to: r0c0}
    - {action: o1S, from: r1c0, to: r2c0}
    - {action: o1E, from: r1c0, to: r1c1}
    - {action: o1N, from: r1c1, to: r0c1}
    - {action: o1S, from: r1c1, to: r2c1}
    - {action: o1E, from: r1c1, to: r1c2}
    - {action: o1W, from: r1c1, to: r1c0}
    - {action: o1N, from: r1c2, to: r0c2}
    - {action: o1S, from: r1c2, to: r2c2}
    - {action: o1E, from: r1c2, to: r1c3}
    - {action: o1W, from: r1c2, to: r1c1}
    - {action: o1S, from: r1c3, to: r2c3}
    - {action: o1W, from: r1c3, to: r1c2}
    - {action: o1N, from: r2c0, to: r1c0}
    - {action: o1E, from: r2c0, to: r2c1}
    - {action: o1N, from: r2c1, to: r1c1}
    - {action: o1S, from: r2c1, to: r3c1}
    - {action: o1E, from: r2c1, to: r2c2}
    - {action: o1W, from: r2c1, to: r2c0}
    - {action: o1N, from: r2c2, to: r1c2}
    - {action: o1S, from: r2c2, to: r3c2}
    - {action: o1E, from: r2c2, to: r2c3}
    - {action: o1W, from: r2c2, to: r2c1}
    - {action: o1N, from: r2c3, to: r1c3}
    - {action: o1S, from: r2c3, to: r3c3}
    - {action: o1W, from: r2c3, to: r2c2}
    - {action: o1N, from: r3c1, to: r2c1}
    - {action: o1E, from: r3c1, to: r3c2}
    - {action: o1N, from: r3c2, to: r2c2}
    - {action: o1E, from: r3c2, to: r3c3}
    - {action: o1W, from: r3c2, to: r3c1}
    - {action: o1N, from: r3c3, to: r2c3}
    - {action: o1W, from: r3c3, to: r3c2}
  silent: null                 # it never stands still
interaction:
  resources: true              # the agent may not enter the obstacle's cell
task:
  visit_all: [r0c3, r3c0]
adversary:
  class: sl
  k: 3
  reads: states                # its words are the cells it enters
  forbidden:                   # the true rule: never x y x (straight back)
    - [r0c0, r0c1, r0c0]
    - [r0c0, r1c0, r0c0]
    - [r0c1, r0c0, r0c1]
    - [r0c1, r0c2, r0c1]
    - [r0c1, r1c1, r0c1]
    - [r0c2, r0c1, r0c2]
    - [r0c2, r1c2, r0c2]
    - [r1c0, r0c0, r1c0]
    - [r1c0, r1c1, r1c0]
    - [r1c0, r2c0, r1c0]
    - [r1c1, r0c1, r1c1]
    - [r1c1, r1c0, r1c1]
    - [r1c1, r1c2, r1c1]
    - [r1c1, r2c1, r1c1]
    - [r1c2, r0c2, r1c2]
    - [r1c2, r1c1, r1c2]
    - [r1c2, r1c3, r1c2]
    - [r1c2, r2c2, r1c2]
    - [r1c3, r1c2, r1c3]
    - [r1c3, r2c3, r1c3]
    - [r2c0, r1c0, r2c0]
    - [r2c0, r2c1, r2c0]
    - [r2c1, r1c1, r2c1]
    - [r2c1, r2c0, r2c1]
    - [r2c1, r2c2, r2c1]
    - [r2c1, r3c1, r2c1]
    - [r2c2, r1c2, r2c2]
    - [r2c2, r2c1, r2c2]
    - [r2c2, r2c3, r2c2]
    - [r2c2, r3c2, r2c2]
    - [r2c3, r1c3, r2c3]
    - [r2c3, r2c2, r2c3]
    - [r2c3, r3c3, r2c3]
    - [r3c1, r2c1, r3c1]
    - [r3c1, r3c2, r3c1]
    - [r3c2, r2c2, r3c2]
    - [r3c2, r3c1, r3c2]
    - [r3c2, r3c3, r3c2]
    - [r3c3, r2c3, r3c3]
    - [r3c3, r3c2, r3c3]
