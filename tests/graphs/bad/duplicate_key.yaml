components:
  - name: a
    type: constant
    params: {value: 1.0, value: 2.0}
