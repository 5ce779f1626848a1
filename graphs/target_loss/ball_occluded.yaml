# Target loss 2: the ball rolls behind an obstacle. A barrier of discs stands across the field at
# x = -2 m, from y = -2.8 to 2.8, with a gap at y = 0 that only the ball fits through. The team
# converges around the ball at (-4, 0); at t = 6 s the ball is kicked along +x through the gap and
# rolls on to rest near (2.2, 0), 4 m behind the barrier: the robots, held off the barrier by
# their obstacle term, lose sight of it (the barrier hides it, and it is soon beyond the cameras'
# 3 m). The team follows robot 1 around the barrier on the search (OMPL plans the detours), finds
# the ball in the open and converges around it. In Track mode a robot whose line to the ball
# the barrier blocks takes the approach component's detour round an end (search_robot.yaml;
# without it robot 3 ends in front of the gap, 5.96 m from the ball). No walls here (the demo is
# this scenario with them; seeds 1-8 of both converge with 0 contacts).
description: "Target loss: ball kicked through a gap in a barrier, out of sight behind it"
clock: {mode: simulated, step: 0.001, duration: 45.0, seed: 1}
include:
  - file: team3_search.yaml
    with:
      robots: [[1, -3.0, -1.3, 0.0], [2, -5.2, -0.8, 0.0], [3, -4.0, 1.6, 0.0]]
      ball_position: [-4.0, 0.0]
      walls: false
      nmpfc_walls: []
      obstacles: [[-2.0, -2.5, 0.3], [-2.0, -2.0, 0.3], [-2.0, -1.5, 0.3], [-2.0, -1.0, 0.3], [-2.0, -0.5, 0.3],
                  [-2.0, 0.5, 0.3], [-2.0, 1.0, 0.3], [-2.0, 1.5, 0.3], [-2.0, 2.0, 0.3], [-2.0, 2.5, 0.3]]
      kicks: [[6.0, 1.9, 0.0]]
