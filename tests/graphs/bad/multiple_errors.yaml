clock: {step: 0.001, duration: 2.0}
components:
  - {name: src, type: constant, rate: 300}
  - {name: w, type: widget, params: {speed: 9}}
  - {name: g, type: gian}
  - {name: h, type: gain}
connections:
  - {from: src.out, to: h.input}
