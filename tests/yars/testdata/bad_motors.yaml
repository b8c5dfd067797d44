urdf: ok_minimal.urdf
motors: [hinge, elbow]
