external: [src.out, noport]
components:
  - {name: g, type: gain}
connections:
  - {from: src.out, to: g.in}
