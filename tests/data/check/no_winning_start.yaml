# yaml-language-server: $schema=../../../docs/spec.schema.json
# The environment's only state keeps the agent's one move blocked.
agent:
  states: [1, 2]
  initial: [1]
  transitions: [[1, go, 2]]
environment:
  states: [x]
interaction:
  agent_blocked: [{agent: 1, environment: x, actions: [go]}]
task:
  reach: [2]
adversary: {class: sl, k: 1}
