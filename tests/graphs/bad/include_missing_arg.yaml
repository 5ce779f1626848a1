include:
  - file: ../good/team/member.yaml
    with: {gain: 2.0}
