components:
  - {name: g, type: gain}
external: [src.out]
connections:
  - {from: src.out, to: g.in}
