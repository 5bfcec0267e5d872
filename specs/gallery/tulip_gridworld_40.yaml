# yaml-language-server: $schema=../../docs/spec.schema.json
# TuLiP's narrow-passage gridworld: two rooms joined by a one-cell tube in row N/2; change N.
name: tulip-gridworld-40
description: The robot must reach the goal (0, N-1); an obstacle that may move or stay never enters the goal or the robot's cell.
constants:
  N: 40
  wall_from: 3 * N / 10                  # walls fill the columns wall_from .. wall_to
  wall_to: N - 1 - 3 * N / 10
agent:                                   # the robot moves first, one cell every turn
  vars: {r: 0..N-1, c: 0..N-1}
  where: "c < wall_from or c > wall_to or r == N / 2"
  moves:
    N: {when: "r > 0", then: {r: "r - 1"}}
    S: {when: "r < N - 1", then: {r: "r + 1"}}
    E: {when: "c < N - 1", then: {c: "c + 1"}}
    W: {when: "c > 0", then: {c: "c - 1"}}
  blocked_when: "r == obs_r and c == obs_c"
environment:                             # the obstacle: one cell or stay (the silent move)
  vars: {obs_r: 0..N-1, obs_c: 0..N-1}
  where: "(obs_c < wall_from or obs_c > wall_to or obs_r == N / 2) and not (obs_r == 0 and obs_c == N - 1)"
  moves:
    oN: {when: "obs_r > 0", then: {obs_r: "obs_r - 1"}}
    oS: {when: "obs_r < N - 1", then: {obs_r: "obs_r + 1"}}
    oE: {when: "obs_c < N - 1", then: {obs_c: "obs_c + 1"}}
    oW: {when: "obs_c > 0", then: {obs_c: "obs_c - 1"}}
  silent: stay
  blocked_when: "obs_r == r and obs_c == c"
task: {reach: "r == 0 and c == N - 1"}
