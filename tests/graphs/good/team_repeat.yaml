# Three members from one include repeated over a list; the sum takes every gain's output but
# g_1's, in the members' order.
clock: {step: 0.01, duration: 1.0, seed: 3}
args:
  members: [[1, 1.0], [2, 10.0], [3, 100.0]]  # [[id, gain], ...]
include:
  - file: team/member.yaml
    for_each: "${members}"
    as: m
    with: {id: "${m[0]}", gain: "${m[1]}"}
components:
  - {name: total, type: sum}
connections:
  - {from: "g_*.out", except: g_1.out, to: total.in}
