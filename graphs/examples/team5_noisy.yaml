# graphs/examples/team5.yaml with the real replicas' cameras: vision noise of eq. 16, 0.7 m/s and
# the best-ball estimator, as graphs/paper/real1_convergence.yaml runs three robots. The ball lies
# still: the team must come to rest around it, not only reach the ring.
description: "A team of five with the real replicas' noisy cameras (Real 1's settings)"
clock: {mode: simulated, step: 0.001, duration: 25.0, seed: 1}
include:
  - file: ../team/team.yaml
    with:
      robots: [[1, -4.5, -2.5, 0.0], [2, -4.0, 2.0, -0.5], [3, 0.0, 3.0, -1.57],
               [4, 4.0, 1.5, 3.14], [5, 3.0, -2.8, 2.0]]
      ball_position: [0.5, 0.0]
      v_max: 0.7
      noise: true
      estimator: best_ball
