components:
  - {name: src, type: constant}
  - {name: g_1, type: gain}
connections:
  - {from: src.out, to: "g_*.in"}
