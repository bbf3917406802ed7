// The GL declarations of the VTK vtkfx is built against, in one place: GLEW's (vtk_glew.h) in
// VTK 9.1 to 9.3, glad's (vtk_glad.h) from VTK 9.4, which replaced GLEW by glad. Either comes
// with VTK::RenderingOpenGL2 (its public dependency: VTK::glew, then VTK::glad). Private to
// vtkfx::Effects; the effects use core GL 3.2 names only, which both declare.
#ifndef vtkfxOpenGL_h
#define vtkfxOpenGL_h

#include "vtkVersionMacros.h" // VTK_VERSION_NUMBER

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#include "vtk_glad.h"
#else
#include "vtk_glew.h"
#endif

#endif
