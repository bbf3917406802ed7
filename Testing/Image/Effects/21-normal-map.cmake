# Normal mapping (vtkFXNormalMapEffect, book chapter 21): checked against CPU models of both
# frames (and cos t on a tilted constant map) in Unit/TestNormalMapEffect.cxx; these pin the
# pictures. The made-up planet's relief (Data/planet_normal.png) on a 32 x 32 sphere under a low
# sun, VTK's own texture giving the colours: the point tangents' frame, then the derivatives'.
set(bumps_scene --size ${s} --source textured-sphere:resolution=32 --texture ${d}/planet_map.png --ambient 0.03 --light directional:dir=-2.2,0.9,-1.0 --camera-position 0.6,-2.4,0.7 --focal-point 0,0,0 --view-up 0,0,1 --background 0.01,0.01,0.03)
vtkfx_render_test(normal_map_tangents ${bumps_scene} --effect normal-map:map=${d}/planet_normal.png,strength=3)
vtkfx_render_test(normal_map_derivatives ${bumps_scene} --effect normal-map:map=${d}/planet_normal.png,strength=3,frame=derivatives,filter=linear)
