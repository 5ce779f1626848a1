# One robot of the team with the target-absence layer of issue 5: the robot of
# graphs/team/robot.yaml (camera, cooperative estimator, NMPFC) plus its mode switch, search
# planner and path follower. The NMPFC takes the mode: cost (18) in Track, cost (19) toward the
# leader in Follow; the leader in Follow is driven by its path follower instead (each publishes
# only when the other does not; the plant keeps the newest). In Track mode the approach component
# hands the NMPFC a detour when the straight line to the target is blocked. The robot's own settings (K1, K2,
# B_FC, lambda_a, the estimator's noise) are robot.yaml's.
args:
  id: null                  # robot id (1-based, as in the paper)
  leader: null              # preferred leader in target absence (the paper's fixed leader)
  process: "robot_${id}"    # the process this robot's components run in when the team is split
  p_val: 0.0                # P_val of (18d): -1 behind the moving ball, 0 beside it, 1 in front
  p_val_follow: 1.0         # P_val of (19c): 1 behind the leader, 0 beside it, -1 ahead of it
  v_max: 1.5                # [m/s] robots in formation: 1.5 in the simulations, 0.7 real (section 3)
  leader_speed: 1.0         # [m/s] the searching leader: 1 in the simulations, 0.5 real (section 3)
  noise: false              # vision noise of eq. 16: off in the simulations, on in the real replicas
  vision_range: 10.0        # [m] targets farther away are not seen
  estimator: fused          # fused, or best_ball as the paper's real robots chose their ball
  t_lost: 1.0               # [s] no robot saw the target this long: search
  t_found: 0.5              # [s] the fused estimate visible this long: track again
  t_leader: 0.5             # [s] a robot whose state is silent this long is dead
  initial: track            # mode before anything is known (track or follow)
  area: [-6.0, -4.0, 6.0, 4.0]  # [m] area the leader searches: [x_min, y_min, x_max, y_max]
  margin: [1.8, 1.8]        # [m] lawnmower lanes' inset from the area's edges (D_val + room)
  spacing: 3.0              # [m] largest distance between lawnmower lanes
  team_source: plant        # whose `states` mode switch and planner hear (a team_dropout in leader_lost)
  cmd_sink: plant           # who takes this robot's `commands` (a cmd_dropout for a dying robot)
  d_val: 1.2                # [m] D_val: the distance kept to the target (the approach's "blocked"
                            # judges the line to D_val short of it) or to the leader
  walls: []                 # [m] walls the NMPFC, planner and approach keep off: [x_min, y_min, x_max, y_max]; [] = none
include:
  - file: ../team/robot.yaml
    with: {id: "${id}", p_val: "${p_val}",
           p_val_follow: "${p_val_follow}", v_max: "${v_max}", noise: "${noise}",
           vision_range: "${vision_range}", estimator: "${estimator}", cmd_sink: "${cmd_sink}",
           process: "${process}", walls: "${walls}", d_val: "${d_val}"}
components:
  - name: "mode_${id}"
    type: mode_switch
    process: "${process}"
    rate: 100
    params:
      id: "${id}"
      leader: "${leader}"
      t_lost: "${t_lost}"
      t_found: "${t_found}"
      t_leader: "${t_leader}"
      initial: "${initial}"
  - name: "planner_${id}"
    type: leader_planner
    process: "${process}"
    rate: 20
    params: {id: "${id}", area: "${area}", margin: "${margin}", spacing: "${spacing}", walls: "${walls}"}
  # Track mode's way round what blocks the line to the target (a barrier's gap the ball rolled
  # through): the NMPFC heads for its waypoint while a detour is active (nmpfc README, decision 12).
  - name: "approach_${id}"
    type: approach
    process: "${process}"
    rate: 10
    params: {id: "${id}", area: "${area}", walls: "${walls}", d_val: "${d_val}"}
  - name: "follower_${id}"
    type: path_follower
    process: "${process}"
    rate: 50
    params: {id: "${id}", speed: "${leader_speed}"}
connections:
  - {from: "mode_${id}.mode", to: "nmpfc_${id}.mode"}
  - {from: "${team_source}.states", to: "mode_${id}.team"}
  - {from: "estimator_${id}.target", to: "mode_${id}.target"}
  # The mates' cameras (every other camera of the graph): in a team split into processes, a mate
  # whose process dies falls silent here although the plant still publishes its body's state.
  - {from: "vision_*.observation", except: "vision_${id}.observation", to: "mode_${id}.mates"}
  - {from: "${team_source}.states", to: "planner_${id}.team"}
  - {from: "mode_${id}.mode", to: "planner_${id}.mode"}
  - {from: plant.obstacles, to: "planner_${id}.obstacles"}
  - {from: plant.boxes, to: "planner_${id}.boxes"}
  - {from: plant.states, to: "approach_${id}.team"}
  - {from: "estimator_${id}.target", to: "approach_${id}.target"}
  - {from: "mode_${id}.mode", to: "approach_${id}.mode"}
  - {from: plant.obstacles, to: "approach_${id}.obstacles"}
  - {from: plant.boxes, to: "approach_${id}.boxes"}
  - {from: "approach_${id}.detour", to: "nmpfc_${id}.detour"}
  - {from: plant.states, to: "follower_${id}.team"}
  - {from: "planner_${id}.path", to: "follower_${id}.path"}
  - {from: "mode_${id}.mode", to: "follower_${id}.mode"}
  - {from: "follower_${id}.cmd", to: "${cmd_sink}.commands"}
