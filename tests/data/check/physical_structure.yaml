# yaml-language-server: $schema=../../../docs/spec.schema.json
# b only after an even number of a's: the language is not Strictly Local for any k, but the learner
# knows the environment (b only from 'even'), so SL_1 identifies it, and check says so.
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
