include:
  - file: with_plugins.inc.yaml
components:
  - {name: a, type: constant}
