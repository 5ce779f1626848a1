# Target loss 3: the ball leaves the field. No walls here: the team converges around the ball at
# (0, 1), the ball is kicked over the north line at t = 6 s (2 m/s along +y: it would roll 6.6 m)
# and outruns the robots' cameras. After t_lost the team searches the field, not the world
# beyond it: robot 1's lawnmower stays in the 12 x 8 m area. The ball is taken off at t = 10 s,
# once well out, and thrown in at (-3, -2.4) at t = 20 s, where the search finds it.
description: "Target loss: ball kicked out over the north line, thrown back in at 20 s"
clock: {mode: simulated, step: 0.001, duration: 60.0, seed: 1}
include:
  - file: team3_search.yaml
    with:
      robots: [[1, 1.8, 0.0, 0.0], [2, -1.8, 0.0, 0.0], [3, 0.0, -1.0, 0.0]]
      ball_position: [0.0, 1.0]
      walls: false
      nmpfc_walls: []
      kicks: [[6.0, 0.0, 2.0]]
      ball_removals: [[10.0, 20.0, -3.0, -2.4]]
