components:
  - name: w
    type: widget
    params:
      count: 1
      speed: 7.5
