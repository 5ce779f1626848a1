# Track mode past a box, to a ball next to a wall: the NMPFC's obstacle term with boxes (the
# plant's `boxes` output) and walls (the field, the nmpfc `walls` parameter). A 0.6 x 1.6 m box
# stands where robot 2 swings wide on its way to the ball, which lies still 0.7 m from the east
# wall: the team's places around it at D_val = 1.2 m reach past the wall. Without the box and the
# walls in the cost (lambda_4 = 0 and no close zone, as the NMPFC was before it knew them) robot 2
# hits the box and robot 3 the wall; with them, nothing
# (tests/target_loss/target_loss_test.cpp, Obstacles.TrackModeKeepsOffABoxAndAWall).
description: "Track past a box to a ball next to a wall"
clock: {mode: simulated, step: 0.001, duration: 20.0, seed: 1}
include:
  - file: ../team/robot.yaml
    with: {id: 1, walls: [-6.0, -4.0, 6.0, 4.0]}
  - file: ../team/robot.yaml
    with: {id: 2, walls: [-6.0, -4.0, 6.0, 4.0]}
  - file: ../team/robot.yaml
    with: {id: 3, walls: [-6.0, -4.0, 6.0, 4.0]}
components:
  - name: plant
    type: omni_plant
    process: plant
    rate: 100
    params:
      robots: [[1, -3.0, -1.5, 0.0], [2, -3.0, 0.2, 0.0], [3, -3.0, 1.8, 0.0]]
      ball_position: [5.3, 0.0]
      ball_friction: 0.97
      ball_friction_period: 0.1
      walls: true
      boxes: [[1.7, 1.8, 0.6, 1.6, 0.0]]
