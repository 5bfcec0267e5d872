# A grid agent beside a listed environment whose 'blocks' and 'uses' miss the agent's cells:
# the hints speak of the cells (the agent's moves and states are its map's, not fields).
name: grid-beside-listed
agent:
  grid: "S.G"
  initial: [S]
environment:
  states: [x, y]
  blocks: {x: [key]}
  transitions:
    - {from: x, action: a, to: y, uses: [r0c7]}
    - [y, b, x]
task:
  reach: [G]
