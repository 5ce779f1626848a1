# Simulation 4 (section 3.1.4, Fig. 10-11): keeping the formation around a kicked ball. Robots
# 1, 2, 3 start at (0, -1.5), (0, 1.5), (1.5, 0), the ball at (0, 0); P_val = 0, 0, 1 (robot 3 in
# front of the moving ball, the others beside it). The paper gives "a small impulse (kick)" without
# numbers: at t = 6 s, once the formation has settled, the ball is kicked to 1 m/s along +x,
# towards robot 3, and rolls about 3.3 m (B_FC = 0.97 per 0.1 s). 1.5 m/s robots, exact vision.
description: "Simulation 4: keeping the formation around a kicked ball (section 3.1.4)"
clock: {mode: simulated, step: 0.001, duration: 22.0, seed: 1}
include:
  - file: ../team/team3.yaml
    with:
      robots: [[1, 0.0, -1.5, 0.0], [2, 0.0, 1.5, 0.0], [3, 1.5, 0.0, 0.0]]
      ball_position: [0.0, 0.0]
      kicks: [[6.0, 0.8, 0.0]]
      p_val_1: 0.0
      p_val_2: 0.0
      p_val_3: 1.0
