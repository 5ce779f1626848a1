# A first graph: a noisy constant rate integrated over time.
description: constant + noise -> sum -> integrator, probed by a gain
clock: {mode: simulated, step: 0.001, duration: 5.0, seed: 7}
components:
  - {name: rate, type: constant, rate: 100, params: {value: 0.5, after: -0.5, at: 2.5}}
  - {name: jitter, type: noise, rate: 100, params: {sigma: 0.05}}
  - {name: total, type: sum, rate: 100}
  - {name: position, type: integrator, rate: 100}
  - {name: scaled, type: gain, rate: 10, params: {k: 2.0}}
connections:
  - {from: rate.out, to: total.in}
  - {from: jitter.out, to: total.in}
  - {from: total.out, to: position.in}
  - {from: position.out, to: scaled.in}
