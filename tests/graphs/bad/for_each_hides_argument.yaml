args: {ids: [1, 2], id: 9}
include:
  - file: ../good/team/member.yaml
    for_each: "${ids}"
    as: id
    with: {id: "${id}"}
