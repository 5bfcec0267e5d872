# yaml-language-server: $schema=../../../docs/spec.schema.json
# b only after an even number of a's: no k-factor test can count parity, so no SL_k fits.
agent:
  states: [1, 2]
  transitions: [[1, go, 2], [2, back, 1]]
environment:
  states: [even, odd]
  initial: [even]
  transitions: [[even, a, odd], [odd, a, even], [even, b, even]]
task:
  reach: [2]
adversary: {class: sl, k: 2}
