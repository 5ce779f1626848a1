# A team of any size on the simulated 12 x 8 m field with walls: one robot (robot.yaml) per start
# pose in `robots`, in their order, and the plant (plant.yaml). Each robot's estimator fuses its
# own camera and every mate's; each robot runs in its own process robot_<id> when the team is
# split. Every robot takes the same settings; graphs/examples/team2.yaml, team5.yaml and
# team10.yaml include it.
args:
  robots: null              # [[id, x, y, theta], ...]: the start poses [m, m, rad], one robot each
  ball_position: [0.0, 0.0]  # [m]
  kicks: []                 # plant kicks [[t, vx, vy]]
  pushes: []                # plant pushes [[t_start, t_end, body, fx, fy]]
  obstacles: []             # static discs [[x, y, radius]] [m]
  v_max: 1.5                # [m/s] 1.5 in the simulations, 0.7 on the real robots (section 3)
  noise: false              # vision noise of eq. 16 (the real replicas' cameras)
  estimator: fused          # fused, or best_ball as the paper's real robots chose their ball
  vision_range: 10.0        # [m]
  p_val: 0.0                # P_val of (18d), every robot's
  d_val: 1.2                # [m] D_val, the distance kept to the ball
  nmpfc_walls: [-6.0, -4.0, 6.0, 4.0]  # [m] the walls the NMPFCs keep off: the plant's field
include:
  - file: robot.yaml
    for_each: "${robots}"
    as: r
    with: {id: "${r[0]}", v_max: "${v_max}", noise: "${noise}", estimator: "${estimator}",
           vision_range: "${vision_range}", p_val: "${p_val}", d_val: "${d_val}", walls: "${nmpfc_walls}"}
  - file: plant.yaml
    with: {robots: "${robots}", ball_position: "${ball_position}", kicks: "${kicks}", pushes: "${pushes}",
           obstacles: "${obstacles}"}
