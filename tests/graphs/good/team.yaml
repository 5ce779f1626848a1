# Three members from one definition; the top level adds a sum over them.
clock: {step: 0.01, duration: 1.0, seed: 3}
include:
  - {file: team/member.yaml, with: {id: 1}}
  - {file: team/member.yaml, with: {id: 2, gain: 10.0}}
  - file: team/member.yaml
    with: {id: 3, gain: 100.0}
components:
  - {name: total, type: sum}
connections:
  - {from: g_1.out, to: total.in}
  - {from: g_2.out, to: total.in}
  - {from: g_3.out, to: total.in}
