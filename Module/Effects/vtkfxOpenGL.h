// The GL declarations of the VTK vtkfx is built against, in one place: GLEW's (vtk_glew.h) in
// VTK 9.1 to 9.3, glad's (vtk_glad.h) from VTK 9.4, which replaced GLEW by glad. Either comes
// with VTK::RenderingOpenGL2 (its public dependency: VTK::glew, then VTK::glad). Private to
// vtkfx's modules (vtkfx::Headless includes it too: its GL loading differs the same way); the
// effects use core GL 3.2 names only, which both declare.
//
// VTKFX_VTK_GLAD is 1 where VTK loads GL through glad (9.4 and later), else 0. glad reached
// VTK's master on 2024-09-13 (build version 9.3.20240913), so master snapshots from then on
// count as 9.4 here.
#ifndef vtkfxOpenGL_h
#define vtkfxOpenGL_h

#include "vtkVersionMacros.h" // VTK_VERSION_NUMBER

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 20240913)
#define VTKFX_VTK_GLAD 1
#include "vtk_glad.h"
#else
#define VTKFX_VTK_GLAD 0
#include "vtk_glew.h"
#endif

#endif
