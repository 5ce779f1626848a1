# One team member: a constant source and a gain, named by id, in a process of its own when the
# team is split (a default may use the arguments before it).
args: {id: null, gain: 1.0, process: "member_${id}"}
components:
  - {name: "src_${id}", type: constant, params: {value: "${id}"}, process: "${process}"}
  - {name: "g_${id}", type: gain, params: {k: "${gain}"}, process: "${process}"}
connections:
  - {from: "src_${id}.out", to: "g_${id}.in"}
