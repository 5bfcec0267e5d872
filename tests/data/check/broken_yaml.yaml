# yaml-language-server: $schema=../../../docs/spec.schema.json
# Not YAML: an unclosed flow sequence.
agent:
  states: [1, 2
environment:
  states: [x]
