# Simulation 3 (section 3.1.3, Fig. 9): the leader following. No target on the field; robot 2
# leads a search and robots 1 and 3 follow it with cost (19), P_val = 1 (robot 1, behind the
# leader) and 0 (robot 3, beside it). Starts (4.3, -3.1), (4.3, 0), (4.3, 5.1) for robots 2, 1, 3,
# facing -x (the paper prints no headings). Robot 3 starts 5.1 m off the centre line, so the
# paper's field is wider than 8 m: here it is 18 x 12 m (walls at x = +-9, y = +-6), and the
# leader searches the preset 12 x 8 m area in the middle with two lawnmower lanes, inset 1.5 m
# and 1 m, which reproduces the paper's leader path: turns at (-4.5, -3), (-4.5, 3), (4.5, 3)
# (the paper reports (-4.3, -3), (-4.5, 3), (4.5, 3)). Leader 1 m/s, followers up to 1.5 m/s.
description: "Simulation 3: the leader following (section 3.1.3)"
clock: {mode: simulated, step: 0.001, duration: 30.0, seed: 1}
include:
  - file: ../target_loss/search_robot.yaml
    with: {id: 1, leader: 2, p_val_follow: 1.0, initial: follow,
           margin: [1.5, 1.0], spacing: 6.0,
           walls: [-9.0, -6.0, 9.0, 6.0]}
  - file: ../target_loss/search_robot.yaml
    with: {id: 2, leader: 2, initial: follow, margin: [1.5, 1.0], spacing: 6.0,
           walls: [-9.0, -6.0, 9.0, 6.0]}
  - file: ../target_loss/search_robot.yaml
    with: {id: 3, leader: 2, p_val_follow: 0.0, initial: follow,
           margin: [1.5, 1.0], spacing: 6.0,
           walls: [-9.0, -6.0, 9.0, 6.0]}
components:
  - name: plant
    type: omni_plant
    process: plant
    rate: 100
    params:
      robots: [[1, 4.3, 0.0, 3.141592653589793], [2, 4.3, -3.1, 3.141592653589793],
               [3, 4.3, 5.1, 3.141592653589793]]
      ball_present: false
      ball_friction: 0.97
      ball_friction_period: 0.1
      field_length: 18.0
      field_width: 12.0
      walls: true
