components:
  - {name: a, type: constant}
  - {name: g, type: gain}
  - {name: h, type: gain}
connections:
  - {from: a.out, to: g.in, qos: reliable}
  - {from: a.out, to: h.in, qos: [event]}
