components:
  - {name: src, type: constant}
  - name: g
    type: gain
