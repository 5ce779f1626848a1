# Two robots of graphs/team/team.yaml converging on the ball at the centre from opposite corners.
description: "A team of two: graphs/team/team.yaml with two start poses"
clock: {mode: simulated, step: 0.001, duration: 25.0, seed: 1}
include:
  - file: ../team/team.yaml
    with:
      robots: [[1, -4.0, -2.5, 0.0], [2, 4.0, 2.5, 3.141592653589793]]
