# The three-robot team with the target-absence layer on a field without a ball, on the wall clock:
# no robot ever sees a target, so after t_lost the team follows robot 1 searching the field
# (tests/dds/leader_killed_test.sh kills and restarts robot_1 while it leads).
description: "The team searches a field without a ball (wall clock)"
clock: {mode: wall, step: 0.001, duration: 12.0, seed: 1}
include:
  - file: ../../../graphs/target_loss/team3_search.yaml
    with:
      robots: [[1, 2.0, -1.2, 0.0], [2, -2.0, -1.2, 0.0], [3, 0.0, 2.2, 0.0]]
      ball_present: false
