components:
  - name: w
    type: widget
    params:
      count: 1
      sped: 2.0
