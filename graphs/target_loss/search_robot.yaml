# One robot of the team with the target-absence layer of issue 5: the robot of
# graphs/team/robot.yaml (camera, cooperative estimator, NMPFC, the same components and settings)
# plus its mode switch, search planner and path follower. The NMPFC takes the mode: cost (18) in
# Track, cost (19) toward the leader in Follow; the leader in Follow is driven by its path
# follower instead (each publishes only when the other does not; the plant keeps the newest).
#
# This repeats graphs/team/robot.yaml (same components, rates and settings: keep them in step)
# rather than including it, because that file has no argument for the NMPFC's p_val_follow
# (P_val of 19c, which Sim 3 and Real 3 set per robot) nor for the camera's range (the
# target-loss scenarios use a short one, so that the search has to search), and wires its NMPFC's
# cmd to the plant (a silent robot's commands must go through a cmd_dropout). With those as
# arguments there, this file would include it and add the layer only.
args:
  id: null                  # robot id (1-based, as in the paper)
  mate_a: null              # the two teammates whose cameras this robot's estimator also fuses
  mate_b: null
  leader: null              # preferred leader in target absence (the paper's fixed leader)
  p_val: 0.0                # P_val of (18d): -1 behind the moving ball, 0 beside it, 1 in front
  p_val_follow: 1.0         # P_val of (19c): 1 behind the leader, 0 beside it, -1 ahead of it
  v_max: 1.5                # [m/s] robots in formation: 1.5 in the simulations, 0.7 real (section 3)
  leader_speed: 1.0         # [m/s] the searching leader: 1 in the simulations, 0.5 real (section 3)
  noise: false              # vision noise of eq. 16: off in the simulations, on in the real replicas
  vision_range: 10.0        # [m] targets farther away are not seen
  estimator: fused          # fused, or best_ball as the paper's real robots chose their ball
  k1: 0.01                  # K1 of eq. 17
  k2: 0.0012                # K2 of eq. 17 [m]
  b_fc: 0.97                # B_FC of eq. 7 per NMPFC step T = 0.1 s (the plant uses the same)
  velocity_decay: 0.304592  # -ln(B_FC) / T [1/s]
  lambda_a: 300             # NMPFC weight of (18a), as graphs/team/robot.yaml sets it
  accel_noise: 0.05         # [m^2/s^3] the estimator's process noise, as graphs/team/robot.yaml
  t_lost: 1.0               # [s] no robot saw the target this long: search
  t_found: 0.5              # [s] the fused estimate visible this long: track again
  t_leader: 0.5             # [s] a robot whose state is silent this long is dead
  initial: track            # mode before anything is known (track or follow)
  area: [-6.0, -4.0, 6.0, 4.0]  # [m] area the leader searches: [x_min, y_min, x_max, y_max]
  margin: [1.8, 1.8]        # [m] lawnmower lanes' inset from the area's edges (D_val + room)
  spacing: 3.0              # [m] largest distance between lawnmower lanes
  team_source: plant        # whose `states` mode switch and planner hear (a team_dropout in leader_lost)
  cmd_sink: plant           # who takes this robot's `commands` (a cmd_dropout for a dying robot)
components:
  - name: "vision_${id}"
    type: vision
    rate: 25
    params: {id: "${id}", k1: "${k1}", k2: "${k2}", noise: "${noise}", max_range: "${vision_range}"}
  - name: "estimator_${id}"
    type: estimator
    rate: 25
    params: {id: "${id}", mode: "${estimator}", velocity_decay: "${velocity_decay}", accel_noise: "${accel_noise}"}
  - name: "nmpfc_${id}"
    type: nmpfc
    rate: 10
    params:
      id: "${id}"
      p_val: "${p_val}"
      p_val_follow: "${p_val_follow}"
      v_max: "${v_max}"
      k1: "${k1}"
      k2: "${k2}"
      b_fc: "${b_fc}"
      lambda_a: "${lambda_a}"
  - name: "mode_${id}"
    type: mode_switch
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
    rate: 20
    params: {id: "${id}", area: "${area}", margin: "${margin}", spacing: "${spacing}"}
  - name: "follower_${id}"
    type: path_follower
    rate: 50
    params: {id: "${id}", speed: "${leader_speed}"}
connections:
  - {from: plant.states, to: "vision_${id}.states"}
  - {from: plant.ball, to: "vision_${id}.ball"}
  - {from: plant.obstacles, to: "vision_${id}.obstacles"}
  - {from: plant.boxes, to: "vision_${id}.boxes"}
  - {from: "vision_${id}.observation", to: "estimator_${id}.own"}
  - {from: "vision_${mate_a}.observation", to: "estimator_${id}.mates"}
  - {from: "vision_${mate_b}.observation", to: "estimator_${id}.mates"}
  - {from: plant.states, to: "estimator_${id}.team"}
  - {from: plant.states, to: "nmpfc_${id}.team"}
  - {from: "estimator_${id}.target", to: "nmpfc_${id}.target"}
  - {from: plant.obstacles, to: "nmpfc_${id}.obstacles"}
  - {from: "mode_${id}.mode", to: "nmpfc_${id}.mode"}
  - {from: "nmpfc_${id}.cmd", to: "${cmd_sink}.commands"}
  - {from: "${team_source}.states", to: "mode_${id}.team"}
  - {from: "estimator_${id}.target", to: "mode_${id}.target"}
  - {from: "${team_source}.states", to: "planner_${id}.team"}
  - {from: "mode_${id}.mode", to: "planner_${id}.mode"}
  - {from: plant.obstacles, to: "planner_${id}.obstacles"}
  - {from: plant.boxes, to: "planner_${id}.boxes"}
  - {from: plant.states, to: "follower_${id}.team"}
  - {from: "planner_${id}.path", to: "follower_${id}.path"}
  - {from: "mode_${id}.mode", to: "follower_${id}.mode"}
  - {from: "follower_${id}.cmd", to: "${cmd_sink}.commands"}
