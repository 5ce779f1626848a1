include:
  - file: ../good/team/member.yaml
    for_each: [[1, 2.0], [2, 3.0]]
    as: m
    with: {id: "${m[0]}", gain: "${m[2]}"}
