plugins: [libmine.so]
components:
  - {name: b, type: constant}
