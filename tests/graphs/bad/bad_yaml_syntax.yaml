clock: {step: 0.001, duration: 1.0
components:
  - {name: a, type: constant}
