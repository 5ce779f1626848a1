include:
  - file: include_cycle.yaml
