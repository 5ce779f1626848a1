components:
  - {name: w, type: widget, params: {count: 1}}
  - {name: g, type: gain}
connections:
  - from: w.pose
    to: g.in
