components:
  - name: w
    type: widget
    params:
      count: 2.5
