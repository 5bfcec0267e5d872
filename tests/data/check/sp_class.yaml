# yaml-language-server: $schema=../../../docs/spec.schema.json
# SP declared for an adversary with no rule: it makes every move its own transitions allow, which
# a learner of any k identifies (x cannot read b, nor y a, but no learner would switch those on).
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x, y]
  transitions: [[x, a, y], [y, b, x]]
task:
  reach: [2]
adversary: {class: sp, k: 2}
