# The paper's three-robot team on the simulated 12 x 8 m field with walls: three robots
# (robot.yaml) and the plant (plant.yaml). The scenarios of graphs/paper/ include this file with
# their start poses.
args:
  robots: null              # [[id, x, y, theta], ...]: the start poses
  ball_position: [0.0, 0.0]  # [m]
  kicks: []                 # plant kicks [[t, vx, vy]]
  pushes: []                # plant pushes [[t_start, t_end, body, fx, fy]]
  p_val_1: 0.0
  p_val_2: 0.0
  p_val_3: 0.0
  v_max: 1.5
  noise: false
  estimator: fused
include:
  - file: robot.yaml
    with: {id: 1, p_val: "${p_val_1}", v_max: "${v_max}", noise: "${noise}", estimator: "${estimator}"}
  - file: robot.yaml
    with: {id: 2, p_val: "${p_val_2}", v_max: "${v_max}", noise: "${noise}", estimator: "${estimator}"}
  - file: robot.yaml
    with: {id: 3, p_val: "${p_val_3}", v_max: "${v_max}", noise: "${noise}", estimator: "${estimator}"}
  - file: plant.yaml
    with: {robots: "${robots}", ball_position: "${ball_position}", kicks: "${kicks}", pushes: "${pushes}"}
