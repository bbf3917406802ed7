# Textured spheres (vtkFXSphericalTextureEffect, book chapters 16 and 17): checked against a CPU
# model of the direction and GL's bilinear lookup in Unit/TestSphericalTextureEffect.cxx; these
# pin the pictures. The made-up planet (Data/planet_map.png) from above its north pole's latitude.
set(planet_view --size ${s} --camera-position 1.2,-2.2,2.4 --focal-point 0,0,0 --view-up 0,0,1 --background 0.01,0.01,0.03)
vtkfx_render_test(spherical_texture_pole ${planet_view} --source textured-sphere:resolution=16 --lighting off --effect spherical-texture:map=${d}/planet_map.png,filter=linear)
vtkfx_render_test(spherical_texture_lit ${planet_view} --source sphere:resolution=64 --ambient 0.08 --diffuse 0.9 --specular 0.35 --specular-power 25 --light directional:dir=-1,0.5,-0.4,color=1,0.95,0.85 --effect spherical-texture:map=${d}/planet_map.png)
vtkfx_render_test(spherical_texture_turned ${planet_view} --source sphere:resolution=48 --lighting off --effect spherical-texture:map=${d}/planet_map.png,pole=0,1,1,prime=1,0,0)
# VTK's own texture through vtkTexturedSphereSource's coordinates (the cheap way, pinched at the pole)
vtkfx_render_test(spherical_texture_vtk_vertex ${planet_view} --source textured-sphere:resolution=16 --lighting off --texture ${d}/planet_map.png)
