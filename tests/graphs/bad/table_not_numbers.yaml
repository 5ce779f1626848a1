components:
  - name: w
    type: widget
    params:
      count: 1
      poses: [[0, zero, 0]]
