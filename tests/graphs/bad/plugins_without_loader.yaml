plugins: [libmine.so, [nested]]
components:
  - {name: a, type: constant}
