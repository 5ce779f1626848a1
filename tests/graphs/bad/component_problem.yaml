components:
  - name: w
    type: widget
    params:
      count: 3
      poses: [[0, 0, 0]]
