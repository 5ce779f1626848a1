clock: {mode: fast, step: 0.001}
components:
  - {name: a, type: constant}
