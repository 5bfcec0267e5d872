# yaml-language-server: $schema=../../../docs/spec.schema.json
# Golden export spec: names that DOT, HTML and JSON must keep as text.
name: 'evil "names"'
agent:
  states: ['"]; evil [', '<b>bold</b>', 'back\slash', "new\nline"]
  initial: ['"]; evil [']
  adjacency:
    '"]; evil [': ['<b>bold</b>', 'back\slash']
    '<b>bold</b>': ["new\nline"]
environment:
  states: ['{x|y}']
task:
  reach: ["new\nline"]
