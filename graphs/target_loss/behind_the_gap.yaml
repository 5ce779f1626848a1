# Track mode from behind a barrier's gap (the trap of ball_occluded and the demo, set up
# directly): the barrier of graphs/target_loss/ball_occluded.yaml across the field at x = -2 m
# with its 0.4 m gap at y = 0 (robots are 0.5 m wide), the ball still at (2.2, 0) with robots 1
# and 2 beside it, robot 3 at (-3.7, 0) right behind the gap, the field's walls 1.2 m beyond the
# barrier's ends. Straight at the ball, robot 3's NMPFC settles in front of the gap (pulled by
# (18b), pushed back by (18f)); its approach component's detour takes it round the barrier's end
# to its place at D_val (tests/target_loss/target_loss_test.cpp, Obstacles.DetourLeavesTheTrapBehindAGap;
# nmpfc_3.detour=false is the trap).
description: "Track mode from behind a barrier's gap: the approach detour round the barrier"
clock: {mode: simulated, step: 0.001, duration: 30.0, seed: 1}
include:
  - file: team3_search.yaml
    with:
      robots: [[1, 3.4, 0.0, 3.14159], [2, 1.6, -1.04, 1.0472], [3, -3.7, 0.0, 0.0]]
      ball_position: [2.2, 0.0]
      walls: true
      obstacles: [[-2.0, -2.5, 0.3], [-2.0, -2.0, 0.3], [-2.0, -1.5, 0.3], [-2.0, -1.0, 0.3], [-2.0, -0.5, 0.3],
                  [-2.0, 0.5, 0.3], [-2.0, 1.0, 0.3], [-2.0, 1.5, 0.3], [-2.0, 2.0, 0.3], [-2.0, 2.5, 0.3]]
