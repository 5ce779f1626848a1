# cohort's plant with this repository's ball_speed monitor: the ball is kicked at 1 s and rolls
# out its speed. `ball_monitor` is found in COHORT_PLUGIN_PATH (a path with a '/' would be
# relative to this file).
description: "the ball kicked on the paper's field, its speed monitored"
clock: {mode: simulated, step: 0.001, duration: 3.0, seed: 1}
plugins: [ball_monitor]
components:
  - name: plant
    type: omni_plant
    rate: 100
    params:
      robots: [[1, -2.0, 0.0, 0.0]]
      walls: true
      kicks: [[1.0, 4.0, 1.0]]
  - name: ball_speed
    type: ball_speed
    params: {time_constant: 0.1, limit: 3.0}
connections:
  - {from: plant.ball, to: ball_speed.ball}
