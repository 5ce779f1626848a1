plugins: libmine.so
components:
  - {name: a, type: constant}
