# yaml-language-server: $schema=../../../docs/spec.schema.json
# The task comes from a HOA file with a nondeterministic edge: the finding points into it.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [x]
task:
  hoa: bad_hoa.hoa
adversary: {class: sl, k: 1}
