clock: {step: 0.01, duration: 1.0}
components:
  - {name: src, type: constant, rate: 1000}
