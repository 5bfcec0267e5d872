# The triangular apartment of the door-robot case study (Fu et al., Sec. VI-A), in metres.
#
# An inner triangle (room 4) sits inside an outer triangle; the ring between them is cut into
# three quadrilaterals (rooms 1 bottom, 2 right, 3 left) by the segments joining corresponding
# vertices, so every pair of rooms shares a wall and each pair gets one door (the door table):
#   a: 1-2   b: 1-3   c: 2-3   d: 3-4   e: 1-4   f: 2-4
# Each door spans the middle 30% of its wall. The inner triangle is the outer one scaled by 0.4
# about its centroid (1.5, 0.8667), so the ring is 0.52 m wide; the robot is a Khepera II sized
# unicycle. Paste this section into a spec to give it a world (docs/hybrid.md).
world:
  rooms:
    1: [[0.0, 0.0], [3.0, 0.0], [2.1, 0.52], [0.9, 0.52]]
    2: [[3.0, 0.0], [1.5, 2.6], [1.5, 1.56], [2.1, 0.52]]
    3: [[1.5, 2.6], [0.0, 0.0], [0.9, 0.52], [1.5, 1.56]]
    4: [[0.9, 0.52], [2.1, 0.52], [1.5, 1.56]]
  doors:
    a: {between: [1, 2], segment: [[2.685, 0.182], [2.415, 0.338]]}
    b: {between: [1, 3], segment: [[0.315, 0.182], [0.585, 0.338]]}
    c: {between: [2, 3], segment: [[1.5, 2.236], [1.5, 1.924]]}
    d: {between: [3, 4], segment: [[1.29, 1.196], [1.11, 0.884]]}
    e: {between: [1, 4], segment: [[1.32, 0.52], [1.68, 0.52]]}
    f: {between: [2, 4], segment: [[1.89, 0.884], [1.71, 1.196]]}
  robot:
    offset: 0.04    # l: the controlled point is 4 cm ahead of the wheel axle
    speed: 0.1      # m/s along the flow-through fields
    gain: 10.0      # K of the velocity loop f = K (X - q'), 1/s
    epsilon: 0.03   # Post: within 3 cm of the room's centre
    margin: 0.03    # extra clearance from walls beyond the offset
