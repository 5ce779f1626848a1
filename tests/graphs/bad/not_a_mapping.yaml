- name: a
  type: constant
