components:
  - {name: a, type: constant}
conections:
  - {from: a.out, to: b.in}
