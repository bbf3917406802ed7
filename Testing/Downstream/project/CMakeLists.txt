# A separate VTK application that uses vtkfx the way Documentation/using-vtkfx.md
# says: on screen with vtkfx::Effects alone, headless with vtkfx::Headless too.
cmake_minimum_required(VERSION 3.16)
project(vtkfxDownstream C CXX)

find_package(vtkfx REQUIRED COMPONENTS Effects Headless)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingUI)

# Headless: the OSMesa window. Draws a toon-shaded sphere.
add_executable(downstream_headless main.cxx)
target_compile_definitions(downstream_headless PRIVATE DOWNSTREAM_HEADLESS)
target_link_libraries(downstream_headless PRIVATE vtkfx::Effects vtkfx::Headless VTK::FiltersSources)

# The same with VTK's OpenGL library named before vtkfx on the link line:
# vtkfx::Headless's link options must still put libOSMesa first.
add_executable(downstream_headless_vtk_first main.cxx)
target_compile_definitions(downstream_headless_vtk_first PRIVATE DOWNSTREAM_HEADLESS)
target_link_libraries(downstream_headless_vtk_first PRIVATE
  VTK::RenderingOpenGL2 VTK::FiltersSources vtkfx::Effects vtkfx::Headless)

# On screen: VTK's own window (vtkXOpenGLRenderWindow), vtkfx::Effects alone.
add_executable(downstream_onscreen main.cxx)
target_link_libraries(downstream_onscreen PRIVATE vtkfx::Effects VTK::FiltersSources VTK::RenderingUI)

vtk_module_autoinit(TARGETS downstream_headless downstream_headless_vtk_first downstream_onscreen
  MODULES vtkfx::Effects VTK::FiltersSources VTK::RenderingOpenGL2 VTK::RenderingUI)
