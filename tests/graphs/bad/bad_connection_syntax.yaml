components:
  - {name: a, type: constant}
  - {name: g, type: gain}
connections:
  - {from: a, to: g.in}
