# Target loss 4: the leader is lost. No ball on the field: the team starts in Follow, robot 1
# searching and robots 2 (behind it) and 3 (beside it) following. At t = 12 s robot 1 falls
# silent: its mates stop hearing its state (`link`, a team_dropout between the plant and every
# mode switch and planner) and its controllers' commands stop (`silence_1`; the plant halts it
# after its 0.5 s command timeout). Within t_leader the others elect robot 2, the lowest live id;
# robot 2 starts a fresh search and plans around robot 1 where it was last heard, and robot 3
# follows robot 2.
description: "Target loss: the searching leader falls silent at 12 s; robot 2 takes over"
clock: {mode: simulated, step: 0.001, duration: 35.0, seed: 1}
include:
  - file: team3_search.yaml
    with:
      robots: [[1, 4.0, -2.0, 3.141592653589793], [2, 4.0, 0.0, 3.141592653589793],
               [3, 4.0, 2.0, 3.141592653589793]]
      ball_present: false
      initial: follow
      team_source: link
      cmd_sink_1: silence_1
components:
  - name: link
    type: team_dropout
    process: plant            # the network between the plant and the robots
    rate: 100
    params: {robot: 1, at: 12.0}
  - name: silence_1
    type: cmd_dropout
    process: robot_1
    rate: 100
    params: {at: 12.0}
connections:
  - {from: plant.states, to: link.states}
  - {from: silence_1.commands, to: plant.commands}
