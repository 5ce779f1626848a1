components:
  - {name: g, type: gain}
recorded: [src.out]
connections:
  - {from: src.out, to: g.in}
