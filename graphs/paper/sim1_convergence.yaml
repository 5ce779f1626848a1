# Simulation 1 (section 3.1.1, Fig. 5-6): formation convergence. Robots 1, 2, 3 start at
# (3.5, -1.8), (-3.5, -1.8), (0, 3.5), the ball rests at (0, 0). The paper prints no start headings:
# every robot starts facing +x. 1.5 m/s robots, exact vision.
description: "Simulation 1: formation convergence (section 3.1.1)"
clock: {mode: simulated, step: 0.001, duration: 20.0, seed: 1}
include:
  - file: ../team/team3.yaml
    with:
      robots: [[1, 3.5, -1.8, 0.0], [2, -3.5, -1.8, 0.0], [3, 0.0, 3.5, 0.0]]
      ball_position: [0.0, 0.0]
