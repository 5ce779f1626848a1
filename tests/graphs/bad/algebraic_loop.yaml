components:
  - {name: a, type: gain}
  - {name: b, type: gain}
  - {name: c, type: gain}
connections:
  - {from: a.out, to: b.in}
  - {from: b.out, to: c.in}
  - {from: c.out, to: a.in}
