components:
  - name: w
    type: widget
    params:
      count: 2
      speed: fast
