components:
  - {name: src, type: constant, process: robot-1}
  - {name: g, type: gain, process: main}
connections:
  - {from: src.out, to: g.in}
