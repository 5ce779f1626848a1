# One robot of the paper's team (section 2, Fig. 2): its omnidirectional camera, its cooperative
# target estimator (fusing its own and every mate's observations) and its NMPFC, wired to the
# plant. Included once per robot by team3.yaml and team.yaml (any size), and by
# graphs/target_loss/search_robot.yaml, which adds the target-absence layer on top. Its mates are
# every other camera of the graph (`vision_*`), in the order of the graph's components.
args:
  id: null                  # robot id (1-based, as in the paper)
  process: "robot_${id}"  # the process this robot's components run in when the team is split
  p_val: 0.0                # P_val of (18d): -1 behind the moving ball, 0 beside it, 1 in front
  p_val_follow: 1.0         # P_val of (19c): 1 behind the leader, 0 beside it, -1 ahead of it
                            # (used only when a mode switch puts the NMPFC in Follow)
  v_max: 1.5                # [m/s] 1.5 in the simulations, 0.7 on the real robots (section 3)
  noise: false              # vision noise of eq. 16: off in the simulations, on in the real replicas
  vision_range: 10.0        # [m] targets farther away are not seen
  estimator: fused          # fused, or best_ball as the paper's real robots chose their ball
  k1: 0.01                  # K1 of eq. 17, the same for camera, estimator and controller
  k2: 0.0012                # K2 of eq. 17 [m]
  b_fc: 0.97                # B_FC of eq. 7 per NMPFC step T = 0.1 s (the plant uses the same)
  velocity_decay: 0.304592  # -ln(B_FC) / T [1/s]: the estimator's model of the rolling ball
  lambda_a: 300             # NMPFC weight of (18a), which the paper does not give (Table 1 has
                            # lambda_0..5): the nmpfc's default (its README, decision 3); with
                            # eq. 17 held at D_val inside D_val a lone robot still ends on D_val
  accel_noise: 0.05         # [m^2/s^3] the estimator's process noise: smooth enough for noisy
                            # vision, quick enough for a kicked ball (its gate lets the kick through)
  cmd_sink: plant           # who takes the NMPFC's `commands` (a cmd_dropout for a dying robot)
  walls: []                 # [m] walls the NMPFC keeps off, [x_min, y_min, x_max, y_max] (the plant's
                            # field when it has walls); [] = none
  d_val: 1.2                # [m] D_val, the distance kept to the target or the leader (section 3)
components:
  - name: "vision_${id}"
    type: vision
    process: "${process}"
    rate: 25
    params: {id: "${id}", k1: "${k1}", k2: "${k2}", noise: "${noise}", max_range: "${vision_range}"}
  - name: "estimator_${id}"
    type: estimator
    process: "${process}"
    rate: 25
    params: {id: "${id}", mode: "${estimator}", velocity_decay: "${velocity_decay}", accel_noise: "${accel_noise}"}
  - name: "nmpfc_${id}"
    type: nmpfc
    process: "${process}"
    rate: 10
    params: {id: "${id}", p_val: "${p_val}", p_val_follow: "${p_val_follow}", v_max: "${v_max}", k1: "${k1}",
             k2: "${k2}", b_fc: "${b_fc}", lambda_a: "${lambda_a}", d_val: "${d_val}", walls: "${walls}"}
connections:
  - {from: plant.states, to: "vision_${id}.states"}
  - {from: plant.ball, to: "vision_${id}.ball"}
  - {from: plant.obstacles, to: "vision_${id}.obstacles"}
  - {from: plant.boxes, to: "vision_${id}.boxes"}
  - {from: "vision_${id}.observation", to: "estimator_${id}.own"}
  - {from: "vision_*.observation", except: "vision_${id}.observation", to: "estimator_${id}.mates"}
  - {from: plant.states, to: "estimator_${id}.team"}
  - {from: plant.states, to: "nmpfc_${id}.team"}
  - {from: "estimator_${id}.target", to: "nmpfc_${id}.target"}
  - {from: plant.obstacles, to: "nmpfc_${id}.obstacles"}
  - {from: plant.boxes, to: "nmpfc_${id}.boxes"}
  - {from: "nmpfc_${id}.cmd", to: "${cmd_sink}.commands"}
