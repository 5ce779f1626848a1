# Real experiment 4 (section 3.2.4, Fig. 19-21) replayed in simulation: robots 1, 2, 3 start at
# (0, 1.5), (0, -1.5), (-1.5, 0), the ball at (0, 0); P_val as in Simulation 4 (0, 0, 1). The real
# ball was pushed along a straight line with a stick: here a 0.45 N push on the 0.45 kg ball for
# 0.5 s from t = 8 s, along -x (towards robot 3), to about 0.5 m/s. 0.7 m/s robots, vision noise
# (eq. 16) and the "best ball".
description: "Real experiment 4 replica: keeping the formation around a pushed ball (section 3.2.4)"
clock: {mode: simulated, step: 0.001, duration: 25.0, seed: 1}
include:
  - file: ../team/team3.yaml
    with:
      robots: [[1, 0.0, 1.5, 0.0], [2, 0.0, -1.5, 0.0], [3, -1.5, 0.0, 0.0]]
      ball_position: [0.0, 0.0]
      pushes: [[8.0, 8.5, 0, -0.45, 0.0]]
      p_val_1: 0.0
      p_val_2: 0.0
      p_val_3: 1.0
      v_max: 0.7
      noise: true
      estimator: best_ball
