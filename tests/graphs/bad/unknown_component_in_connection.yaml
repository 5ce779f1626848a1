components:
  - {name: src, type: constant}
  - {name: g, type: gain}
connections:
  - {from: src.out, to: g.in}
  - {from: sorc.out, to: g.in}
