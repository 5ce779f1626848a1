include:
  - file: ../good/team/member.yaml
    as: i
    with: {id: 1}
