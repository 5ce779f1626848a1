# The downstream half of the paper's team, fed from a recording: the three cooperative estimators
# and NMPFCs of graphs/team/robot.yaml (same names and parameters, without the boxes and walls that
# Simulation 1 does not have), reading the plant's states
# and obstacles and the three cameras' observations from a recording of Simulation 1 instead of
# running the plant and the cameras. On the same inputs and seed they publish what the recorded
# run published, message for message; with --set they show what a parameter would have changed.
#
#   ./build/cohort run graphs/paper/sim1_convergence.yaml --duration 2 --record /tmp/sim1.mcap
#   ./build/cohort check graphs/examples/replay_estimators.yaml --recording /tmp/sim1.mcap
#   ./build/cohort replay /tmp/sim1.mcap --graph graphs/examples/replay_estimators.yaml --rate 0 \
#       --record /tmp/downstream.mcap [--set nmpfc_1.d_val=2.0]
description: estimators + NMPFCs of the three-robot team on recorded plant and camera channels
clock: {mode: simulated, step: 0.001, seed: 1}
external:                    # provided from outside: here by the recording (cohort replay FILE --graph this)
  - plant.states
  - plant.obstacles
  - vision_1.observation
  - vision_2.observation
  - vision_3.observation
components:
  - {name: estimator_1, type: estimator, rate: 25,
     params: {id: 1, mode: fused, velocity_decay: 0.304592, accel_noise: 0.05}}
  - {name: estimator_2, type: estimator, rate: 25,
     params: {id: 2, mode: fused, velocity_decay: 0.304592, accel_noise: 0.05}}
  - {name: estimator_3, type: estimator, rate: 25,
     params: {id: 3, mode: fused, velocity_decay: 0.304592, accel_noise: 0.05}}
  - {name: nmpfc_1, type: nmpfc, rate: 10,
     params: {id: 1, p_val: 0.0, p_val_follow: 1.0, v_max: 1.5, k1: 0.01, k2: 0.0012, b_fc: 0.97, lambda_a: 300}}
  - {name: nmpfc_2, type: nmpfc, rate: 10,
     params: {id: 2, p_val: 0.0, p_val_follow: 1.0, v_max: 1.5, k1: 0.01, k2: 0.0012, b_fc: 0.97, lambda_a: 300}}
  - {name: nmpfc_3, type: nmpfc, rate: 10,
     params: {id: 3, p_val: 0.0, p_val_follow: 1.0, v_max: 1.5, k1: 0.01, k2: 0.0012, b_fc: 0.97, lambda_a: 300}}
connections:
  - {from: vision_1.observation, to: estimator_1.own}
  - {from: vision_2.observation, to: estimator_1.mates}
  - {from: vision_3.observation, to: estimator_1.mates}
  - {from: vision_2.observation, to: estimator_2.own}
  - {from: vision_1.observation, to: estimator_2.mates}
  - {from: vision_3.observation, to: estimator_2.mates}
  - {from: vision_3.observation, to: estimator_3.own}
  - {from: vision_1.observation, to: estimator_3.mates}
  - {from: vision_2.observation, to: estimator_3.mates}
  - {from: plant.states, to: estimator_1.team}
  - {from: plant.states, to: estimator_2.team}
  - {from: plant.states, to: estimator_3.team}
  - {from: plant.states, to: nmpfc_1.team}
  - {from: plant.states, to: nmpfc_2.team}
  - {from: plant.states, to: nmpfc_3.team}
  - {from: estimator_1.target, to: nmpfc_1.target}
  - {from: estimator_2.target, to: nmpfc_2.target}
  - {from: estimator_3.target, to: nmpfc_3.target}
  - {from: plant.obstacles, to: nmpfc_1.obstacles}
  - {from: plant.obstacles, to: nmpfc_2.obstacles}
  - {from: plant.obstacles, to: nmpfc_3.obstacles}
