# yaml-language-server: $schema=../../../docs/spec.schema.json
# SL_3 is declared where SL_1 is enough (no rule: the adversary is the environment the learner knows).
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x]]
task:
  reach: [2]
adversary: {class: sl, k: 3}
