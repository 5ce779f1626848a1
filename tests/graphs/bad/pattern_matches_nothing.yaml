components:
  - {name: src_1, type: constant}
  - {name: total, type: sum}
connections:
  - {from: "g_*.out", to: total.in}
  - {from: "src_*.in", to: total.in}
