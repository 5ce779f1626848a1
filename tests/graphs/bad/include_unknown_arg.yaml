include:
  - file: ../good/team/member.yaml
    with: {id: 1, gian: 2.0}
