components:
  - name: w
    type: widget
    params: {speed: 2.0}
