include:
  - file: ../good/team/member.yaml
    for_each: [1, 2, 1]
    as: i
    with: {id: "${i}"}
