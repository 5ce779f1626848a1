clock: {step: 0.01}
components:
  - {name: b, type: constant}
