# The simulated 12 x 8 m field of the paper's team: the omni_plant with the ball rolling as the
# NMPFC predicts it. Included by team3.yaml and graphs/target_loss/team3_search.yaml, after their
# robots (the plant steps after them within a tick, as file order decides).
args:
  robots: null              # [[id, x, y, theta], ...]: the start poses
  ball_present: true
  ball_position: [0.0, 0.0]  # [m]
  walls: true
  obstacles: []             # static discs [[x, y, radius]]
  kicks: []                 # [[t, vx, vy]]
  pushes: []                # [[t_start, t_end, body, fx, fy]]
  ball_removals: []         # [[t_remove, t_reinsert, x, y]]
  teleports: []             # [[t, body, x, y, theta]]
  process: plant            # the process the plant runs in when the team is split
components:
  - name: plant
    type: omni_plant
    process: "${process}"
    rate: 100                  # 10 ms steps of two 5 ms SemiExplicitEuler substeps
    params:
      robots: "${robots}"
      ball_present: "${ball_present}"
      ball_position: "${ball_position}"
      ball_friction: 0.97      # B_FC per 0.1 s, as the NMPFC predicts it
      ball_friction_period: 0.1
      walls: "${walls}"
      obstacles: "${obstacles}"
      kicks: "${kicks}"
      pushes: "${pushes}"
      ball_removals: "${ball_removals}"
      teleports: "${teleports}"
