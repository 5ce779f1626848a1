include:
  - file: no_such_team.yaml
components:
  - {name: a, type: constant}
