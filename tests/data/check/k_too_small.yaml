# yaml-language-server: $schema=../../../docs/spec.schema.json
# The environment alternates a and b (SL_2: "aa" and "bb" never occur) but SL_1 is declared.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x]]
task:
  reach: [2]
adversary: {class: sl, k: 1}
