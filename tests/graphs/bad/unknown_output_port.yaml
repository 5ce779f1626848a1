components:
  - {name: src, type: constant}
  - {name: g, type: gain}
connections:
  - {from: src.output, to: g.in}
