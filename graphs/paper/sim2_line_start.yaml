# Simulation 2 (section 3.1.2, Fig. 7-8): convergence from a line, to see the robots avoid each
# other. Robots 1, 2, 3 start at (-5.5, 0), (-4.5, 0), (-3.5, 0), the ball rests at (0, 0). No start
# headings are printed: every robot starts facing +x. 1.5 m/s robots, exact vision.
description: "Simulation 2: formation convergence from a line start (section 3.1.2)"
clock: {mode: simulated, step: 0.001, duration: 25.0, seed: 1}
include:
  - file: ../team/team3.yaml
    with:
      robots: [[1, -5.5, 0.0, 0.0], [2, -4.5, 0.0, 0.0], [3, -3.5, 0.0, 0.0]]
      ball_position: [0.0, 0.0]
