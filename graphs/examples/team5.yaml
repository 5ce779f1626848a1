# Five robots of graphs/team/team.yaml, spread over the field, converging on the ball at (0.5, 0).
description: "A team of five: graphs/team/team.yaml with five start poses"
clock: {mode: simulated, step: 0.001, duration: 25.0, seed: 1}
include:
  - file: ../team/team.yaml
    with:
      robots: [[1, -4.5, -2.5, 0.0], [2, -4.0, 2.0, -0.5], [3, 0.0, 3.0, -1.57],
               [4, 4.0, 1.5, 3.14], [5, 3.0, -2.8, 2.0]]
      ball_position: [0.5, 0.0]
