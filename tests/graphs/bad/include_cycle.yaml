include:
  - file: include_cycle_b.yaml
components:
  - {name: a, type: constant}
