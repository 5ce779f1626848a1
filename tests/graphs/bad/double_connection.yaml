components:
  - {name: a, type: constant}
  - {name: b, type: constant}
  - {name: g, type: gain}
connections:
  - {from: a.out, to: g.in}
  - {from: b.out, to: g.in}
