# Two grid players on maps of one shape but different free cells, the robot's goal avoided by
# the obstacle: their blocks and uses are the maps', so check reports none of them.
name: grid-players
agent:
  grid: |
    ######
    #S..G#
    #.##.#
    #....#
    ######
  initial: [S]
environment:
  grid:
    map: |
      ######
      #...H#
      ######
      ######
      ######
    avoid: [H]
  initial: [r1c2]
  silent: wait
task:
  reach: [G]
