# yaml-language-server: $schema=../../docs/spec.schema.json
name: two-obstacles-3x3
description: >
  An agent on a 3x3 grid must reach the far corner while two identical obstacles (count 2 of one
  environment player, each with its own position) roam the grid; on the environment's turn both
  move at once, a joint move such as o1.N+o2.W. No one enters a cell another is on. From the
  start the agent wins from 5 of its 7 free cells; from the other 2 the obstacles close the ways in.
agent:
  vars: {row: 0..2, col: 0..2}
  initial: "not (row == 1 and col == 1) and not (row == 2 and col == 0)"   # off the obstacles
  moves:
    N: {when: "row > 0", then: {row: "row - 1"}}
    S: {when: "row < 2", then: {row: "row + 1"}}
    W: {when: "col > 0", then: {col: "col - 1"}}
    E: {when: "col < 2", then: {col: "col + 1"}}
    wait: {}
  blocked_when: "(row == o1_r and col == o1_c) or (row == o2_r and col == o2_c)"
environment:
  players:
    - name: o
      count: 2
      vars: {r: 0..2, c: 0..2}
      silent: stay
      initial: [{r: 1, c: 1}, {r: 2, c: 0}]
      moves:
        N: {when: "r > 0", then: {r: "r - 1"}}
        S: {when: "r < 2", then: {r: "r + 1"}}
        W: {when: "c > 0", then: {c: "c - 1"}}
        E: {when: "c < 2", then: {c: "c + 1"}}
      blocked_when: "r == row and c == col"
  blocked_when: "o1_r == o2_r and o1_c == o2_c"
task:
  reach: "row == 0 and col == 2"
