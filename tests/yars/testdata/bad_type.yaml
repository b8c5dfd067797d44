urdf: ok_minimal.urdf
physics:
  substeps: many
