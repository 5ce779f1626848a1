# Real experiment 1 (section 3.2.1, Fig. 12-13) replayed in simulation: robots 1, 2, 3 start at
# (-3, 1.7), (0, -2), (3, 1.7), all oriented 270 degrees, the ball at (0, 0). As on the real robots:
# 0.7 m/s, vision noise (eq. 16) and the "best ball" among the team's observations.
description: "Real experiment 1 replica: formation convergence, 0.7 m/s, noisy vision (section 3.2.1)"
clock: {mode: simulated, step: 0.001, duration: 30.0, seed: 1}
include:
  - file: ../team/team3.yaml
    with:
      robots: [[1, -3.0, 1.7, 4.71238898038469], [2, 0.0, -2.0, 4.71238898038469], [3, 3.0, 1.7, 4.71238898038469]]
      ball_position: [0.0, 0.0]
      v_max: 0.7
      noise: true
      estimator: best_ball
