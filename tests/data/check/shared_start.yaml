# Two grid players on one map, every pair of cells a start: two starts put both on one cell.
name: shared-start
agent:
  grid: &map "A.G"
  initial: [A]
environment:
  grid: {map: *map, avoid: [G]}
  silent: wait
task:
  reach: [G]
