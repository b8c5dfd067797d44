urdf: ok_minimal.urdf
contact:
  sensors:
    - {name: foot, link: toe}
