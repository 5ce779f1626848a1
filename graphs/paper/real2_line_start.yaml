# Real experiment 2 (section 3.2.2, Fig. 14-15) replayed in simulation: robots 1, 2, 3 start in a
# line at (2, 0), (3, 0), (4, 0), the ball at (0, 0); no headings are printed (facing +x). As on
# the real robots: 0.7 m/s, vision noise (eq. 16) and the "best ball".
description: "Real experiment 2 replica: convergence from a line, 0.7 m/s, noisy vision (section 3.2.2)"
clock: {mode: simulated, step: 0.001, duration: 30.0, seed: 1}
include:
  - file: ../team/team3.yaml
    with:
      robots: [[1, 2.0, 0.0, 0.0], [2, 3.0, 0.0, 0.0], [3, 4.0, 0.0, 0.0]]
      ball_position: [0.0, 0.0]
      v_max: 0.7
      noise: true
      estimator: best_ball
