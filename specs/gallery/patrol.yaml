# yaml-language-server: $schema=../../docs/spec.schema.json
name: patrol
description: A guard walks checkpoints 2, 4, 3, 1 in order through the corridors of the built-in door world; an adversary keeps two neighbouring corridors closed and may slide the pair by one corridor or wait.
agent:
  states: [1, 2, 3, 4]       # checkpoints (the rooms of the built-in door world)
  links: {a: [1, 2], b: [1, 3], c: [2, 3], d: [3, 4], e: [1, 4], f: [2, 4]}
environment:
  states: [ab, bc, cd, de, ef, fa]   # the two closed corridors, neighbours in the order a..f
  blocks: by-name
  adjacency:                 # the rule: slide the closed pair one corridor either way
    ab: [bc, fa]
    bc: [ab, cd]
    cd: [bc, de]
    de: [cd, ef]
    ef: [de, fa]
    fa: [ef, ab]
task:
  visit_in_order: [2, 4, 3, 1]
adversary: {class: sl, k: 2}      # the rule is Strictly 2-Local: gisynth learn can learn it
