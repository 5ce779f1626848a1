components:
  - {name: src_1, type: constant}
  - {name: src_2, type: constant}
  - {name: total, type: sum}
connections:
  - {from: "src_*.out", except: src_3.out, to: total.in}
  - {from: src_1.out, except: src_1.out, to: total.in}
