# The paper's three-robot team with the target-absence layer (search_robot.yaml) on the plant of
# graphs/team/plant.yaml (12 x 8 m field with walls), for the target-loss scenarios and the demo.
# Robot 1 is the preferred leader.
# The cameras see 3 m (the paper's simulations see the whole field; a short range makes losing
# and finding the ball a matter of where the team is): three lawnmower lanes 2.2 m apart, inset
# 1.8 m, then pass every point of the field within 1.8 m of the searching leader.
args:
  robots: null              # [[id, x, y, theta], ...]: the start poses
  ball_present: true
  ball_position: [0.0, 0.0]  # [m]
  kicks: []                 # [[t, vx, vy]]
  ball_removals: []         # [[t_remove, t_reinsert, x, y]]
  teleports: []             # [[t, body, x, y, theta]]
  obstacles: []             # static discs [[x, y, radius]]
  walls: true
  nmpfc_walls: [-6.0, -4.0, 6.0, 4.0]  # [m] the walls the NMPFCs keep off: the field's ([] with walls: false)
  vision_range: 3.0         # [m]
  leader: 1
  p_val_1: 0.0              # P_val of (18d), per robot
  p_val_2: 0.0
  p_val_3: 0.0
  p_val_follow_1: 1.0       # P_val of (19c), per robot: 1 behind the leader, 0 beside it
  p_val_follow_2: 1.0
  p_val_follow_3: 0.0
  initial: track
  team_source: plant        # whose `states` the mode switches and planners hear
  cmd_sink_1: plant         # who takes each robot's `commands`
  cmd_sink_2: plant
  cmd_sink_3: plant
include:
  - file: search_robot.yaml
    with: {id: 1, leader: "${leader}", p_val: "${p_val_1}", p_val_follow: "${p_val_follow_1}",
           vision_range: "${vision_range}", initial: "${initial}", team_source: "${team_source}",
           cmd_sink: "${cmd_sink_1}", walls: "${nmpfc_walls}"}
  - file: search_robot.yaml
    with: {id: 2, leader: "${leader}", p_val: "${p_val_2}", p_val_follow: "${p_val_follow_2}",
           vision_range: "${vision_range}", initial: "${initial}", team_source: "${team_source}",
           cmd_sink: "${cmd_sink_2}", walls: "${nmpfc_walls}"}
  - file: search_robot.yaml
    with: {id: 3, leader: "${leader}", p_val: "${p_val_3}", p_val_follow: "${p_val_follow_3}",
           vision_range: "${vision_range}", initial: "${initial}", team_source: "${team_source}",
           cmd_sink: "${cmd_sink_3}", walls: "${nmpfc_walls}"}
  - file: ../team/plant.yaml
    with: {robots: "${robots}", ball_present: "${ball_present}", ball_position: "${ball_position}",
           walls: "${walls}", obstacles: "${obstacles}", kicks: "${kicks}", ball_removals: "${ball_removals}",
           teleports: "${teleports}"}
