vtk_module_add_module(vtkfx::ParaViewRepresentations
  CLASSES vtkFXGeometryRepresentation vtkFXRenderView vtkFXSphereImpostorRepresentation)
# the command layer: what each effect's parameters are and how they make the effect
vtk_module_link(vtkfx::ParaViewRepresentations PRIVATE vtkfxParaViewCommand)
