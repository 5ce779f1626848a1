components:
  - {name: src, type: constant, rate: fast}
