# Ten robots of graphs/team/team.yaml, on an ellipse round the field, converging on the ball at
# the centre (ten robots 1.2 m from the ball are 0.74 m apart: the controller's constants must
# allow for the team's size).
description: "A team of ten: graphs/team/team.yaml with ten start poses"
clock: {mode: simulated, step: 0.001, duration: 25.0, seed: 1}
include:
  - file: ../team/team.yaml
    with:
      robots: [[1, 4.39, 0.89, -2.94], [2, 2.76, 2.40, -2.42], [3, 0.07, 3.00, -1.59],
               [4, -2.65, 2.45, -0.75], [5, -4.35, 0.97, -0.22], [6, -4.39, -0.89, 0.20],
               [7, -2.76, -2.40, 0.72], [8, -0.07, -3.00, 1.55], [9, 2.65, -2.45, 2.40],
               [10, 4.35, -0.97, 2.92]]
