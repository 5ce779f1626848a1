components:
  - name: pos
    type: integrater
