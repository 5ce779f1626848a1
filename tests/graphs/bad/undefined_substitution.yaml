args: {k: 2.0}
components:
  - {name: a, type: constant}
  - {name: g, type: gain, params: {k: "${kk}"}}
connections:
  - {from: a.out, to: g.in}
