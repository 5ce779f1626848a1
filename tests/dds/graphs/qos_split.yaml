# Two processes on the wall clock with one connection between them that asks for more than the
# message type's default (`latched`): both ends must ask DDS for the same QoS, or the reader is
# not matched (tests/dds/split_test.cpp).
description: "A constant in one process scaled in another, over a latched connection"
clock: {mode: wall, step: 0.01, duration: 1.5, seed: 1}
components:
  - {name: level, type: constant, rate: 20, process: source, params: {value: 0.25}}
  - {name: doubled, type: gain, rate: 20, process: scaler, params: {k: 2.0}}
connections:
  - {from: level.out, to: doubled.in, qos: latched}
