clock: {step: 0.001, duration: 1.0}
components:
  - {name: src, type: constant, rate: 300}
