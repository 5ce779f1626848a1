# One team member: a constant source and a gain, named by id.
args: {id: null, gain: 1.0}
components:
  - {name: "src_${id}", type: constant, params: {value: "${id}"}}
  - {name: "g_${id}", type: gain, params: {k: "${gain}"}}
connections:
  - {from: "src_${id}.out", to: "g_${id}.in"}
