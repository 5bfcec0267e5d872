# Two environment actions lead from x to y: a report of the state reached is ambiguous there.
# (Only for that: `gisynth check` says the language is not SL, and room 3 is a dead end.)
name: two-ways
agent:
  states: [1, 2, 3]
  initial: [1]
  transitions:
    - {from: 1, action: go, to: 2}
    - {from: 2, action: up, to: 3}
environment:
  states: [x, y]
  initial: [x]
  transitions:
    - [x, flip, y]
    - [x, slide, y]
    - [y, flip, x]
task:
  reach: [3]
adversary:
  class: sl
  k: 2
