# The default of `make run`: the whole target-loss story of issue 5 in one run, on the paper's
# three-robot team (cameras of 3 m range, robot 1 the preferred leader; see
# graphs/target_loss/team3_search.yaml).
#   0-6 s    converge: the team gathers around the ball at (-4, 0), 1.2 m away, facing it;
#   6 s      kick: the ball rolls along +x through a gap in a barrier of discs across the field;
#   ~9.4 s   lost: no robot has seen it for t_lost = 1 s, and the team switches to Follow;
#            search: robot 1 walks a lawnmower over the field, with OMPL paths around the
#            barrier, robot 2 behind it and robot 3 beside it (cost 19);
#   ~18 s    found: the fused estimate has been visible for t_found = 0.5 s, back to Track;
#   then     reconverge around the ball where it came to rest, near (2.2, 0).
# `cohort run graphs/demo.yaml --trace demo.jsonl` writes every message; --realtime paces it.
# The field has walls; the NMPFCs keep off them (and the barrier's discs) in their obstacle term,
# the leader's planner plans off them (its `walls`), and a robot whose line to the ball the
# barrier blocks in Track mode takes the approach component's detour round its end.
description: "Demo: converge, ball kicked behind a barrier, lost, search, found, reconverge"
clock: {mode: simulated, step: 0.001, duration: 40.0, seed: 1}
include:
  - file: target_loss/team3_search.yaml
    with:
      robots: [[1, -3.0, -1.3, 0.0], [2, -5.2, -0.8, 0.0], [3, -4.0, 1.6, 0.0]]
      ball_position: [-4.0, 0.0]
      walls: true
      obstacles: [[-2.0, -2.5, 0.3], [-2.0, -2.0, 0.3], [-2.0, -1.5, 0.3], [-2.0, -1.0, 0.3], [-2.0, -0.5, 0.3],
                  [-2.0, 0.5, 0.3], [-2.0, 1.0, 0.3], [-2.0, 1.5, 0.3], [-2.0, 2.0, 0.3], [-2.0, 2.5, 0.3]]
      kicks: [[6.0, 1.9, 0.0]]
