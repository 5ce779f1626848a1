components:
  - {name: src, type: constant}
  - {name: g, type: gain}
  - {name: src, type: constant}
connections:
  - {from: src.out, to: g.in}
