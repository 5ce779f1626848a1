components:
  - name: w
    type: widget
    params: {count: 1, mode: medium}
