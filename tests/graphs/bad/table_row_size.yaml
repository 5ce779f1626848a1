components:
  - name: w
    type: widget
    params:
      count: 2
      poses: [[0, 0, 0], [1, 2]]
