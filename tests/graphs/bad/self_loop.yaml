components:
  - {name: s, type: sum}
connections:
  - {from: s.out, to: s.in}
