# vtkfx::Parameters: plain C++ (no vtkObject), so nothing for VTK's wrappers;
# Python reaches the descriptions through the vtkfx package (vtkfx._command).
vtk_module_add_module(vtkfx::Parameters
  SOURCES vtkfxParameters.cxx vtkfxParameterDescription.cxx
  HEADERS vtkfxParameters.h vtkfxParameterDescription.h)
