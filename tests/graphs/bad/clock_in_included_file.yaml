include:
  - file: with_clock.inc.yaml
components:
  - {name: a, type: constant}
