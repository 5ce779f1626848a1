args: {ids: 3}
include:
  - file: ../good/team/member.yaml
    for_each: "${ids}"
    as: i
    with: {id: "${i}"}
