# A separate VTK application that uses vtkfx the way the README says:
# find_package(vtkfx), link vtkfx::Effects, draw through the headless window.
cmake_minimum_required(VERSION 3.16)
project(vtkfxDownstream C CXX)

find_package(vtkfx REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources)

add_executable(downstream main.cxx)
target_link_libraries(downstream PRIVATE vtkfx::Effects VTK::FiltersSources)

# The same program with VTK's OpenGL library named before vtkfx on the link
# line: vtkfx's link options must still put libOSMesa first.
add_executable(downstream_vtk_first main.cxx)
target_link_libraries(downstream_vtk_first PRIVATE VTK::RenderingOpenGL2 VTK::FiltersSources vtkfx::Effects)

vtk_module_autoinit(TARGETS downstream downstream_vtk_first
  MODULES vtkfx::Effects VTK::FiltersSources VTK::RenderingOpenGL2)
