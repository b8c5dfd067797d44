urdf: ok_minimal.urdf
servo:
  kq: 3
