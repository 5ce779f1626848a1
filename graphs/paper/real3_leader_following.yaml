# Real experiment 3 (section 3.2.3, Fig. 16-18): the leader following, replicated in simulation
# with the real robots' settings. Robots 1, 2, 3 start at (3, -2), (3, 0), (3, 2) facing -x (the
# paper prints no headings); robot 1 leads the search, robots 2 and 3 follow with cost (19),
# P_val = -1 (robot 2, ahead of the leader) and 0 (robot 3, beside it). Section 3: the leader
# moves at 0.5 m/s, the followers at up to 0.7 m/s; camera noise on and the "best ball" choice
# as on the real robots (there is no ball here, so they only matter once one appears). The
# search covers the 12 x 8 m field with two lanes like Sim 3's, inset 1.8 m so that robot 2, 1.2 m
# ahead of the leader, stays off the walls at the turns (lanes y = -2.2 and 2.2, x in +-4.2); the
# NMPFCs keep off the walls too (`walls`), and then hold the formation on every stretch after a turn,
# robot 2 coming out of the reversal behind the leader and getting ahead by the end of the first
# lane by the way round (components/nmpfc/side.h; tests/target_loss/target_loss_test.cpp,
# PaperScenario.Real3LeaderFollowing).
description: "Real experiment 3: the leader following (section 3.2.3), simulated replica"
clock: {mode: simulated, step: 0.001, duration: 60.0, seed: 1}
include:
  - file: ../target_loss/search_robot.yaml
    with: {id: 1, leader: 1, v_max: 0.7, leader_speed: 0.5, noise: true,
           estimator: best_ball, initial: follow, margin: [1.8, 1.8], spacing: 6.0,
           walls: [-6.0, -4.0, 6.0, 4.0]}
  - file: ../target_loss/search_robot.yaml
    with: {id: 2, leader: 1, p_val_follow: -1.0, v_max: 0.7, leader_speed: 0.5,
           noise: true, estimator: best_ball, initial: follow, margin: [1.8, 1.8], spacing: 6.0,
           walls: [-6.0, -4.0, 6.0, 4.0]}
  - file: ../target_loss/search_robot.yaml
    with: {id: 3, leader: 1, p_val_follow: 0.0, v_max: 0.7, leader_speed: 0.5,
           noise: true, estimator: best_ball, initial: follow, margin: [1.8, 1.8], spacing: 6.0,
           walls: [-6.0, -4.0, 6.0, 4.0]}
components:
  - name: plant
    type: omni_plant
    process: plant
    rate: 100
    params:
      robots: [[1, 3.0, -2.0, 3.141592653589793], [2, 3.0, 0.0, 3.141592653589793],
               [3, 3.0, 2.0, 3.141592653589793]]
      ball_present: false
      ball_friction: 0.97
      ball_friction_period: 0.1
      walls: true
