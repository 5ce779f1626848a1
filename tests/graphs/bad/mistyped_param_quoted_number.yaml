components:
  - name: w
    type: widget
    params: {count: 1, speed: "1.5"}
