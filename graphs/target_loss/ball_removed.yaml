# Target loss 1: the ball is removed mid-run and reinserted elsewhere later. The team converges
# around the ball at (0, 0) (Sim 1 with the robots starting within camera range), the ball is taken
# off the field at t = 8 s: after t_lost the team follows robot 1 searching the field, and the
# ball, put back at rest at (-3.5, 2.5) at t = 12 s, is found on the search; the team tracks it
# again and converges around it.
description: "Target loss: ball removed at 8 s, reinserted at (-3.5, 2.5) at 12 s"
clock: {mode: simulated, step: 0.001, duration: 60.0, seed: 1}
include:
  - file: team3_search.yaml
    with:
      robots: [[1, 2.0, -1.2, 0.0], [2, -2.0, -1.2, 0.0], [3, 0.0, 2.2, 0.0]]
      ball_position: [0.0, 0.0]
      ball_removals: [[8.0, 12.0, -3.5, 2.5]]
