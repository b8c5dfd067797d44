robot: lost
urdf: does_not_exist.urdf
