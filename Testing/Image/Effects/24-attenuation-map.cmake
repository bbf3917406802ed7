# Light attenuation from a lookup image (vtkFXAttenuationMapEffect, book chapter 24): checked
# against a CPU model, and a map sampled from VTK's formula against the formula within linear
# interpolation's bound, in Unit/TestAttenuationMapEffect.cxx; these pin the pictures. A lamp
# low over a floor and a sphere: VTK's inverse square 1 / (1 + d^2) (no map), then the map of
# Data/attenuation_smooth.png over 4 units, which ends the light with no edge.
set(attenuation_scene --size ${s} --source plane:size=8,resolution=96 --color 0.85,0.85,0.8 --source sphere:radius=0.6,center=1,0.5,0.6,resolution=64 --color 0.5,0.7,0.9 --specular 0.4 --specular-power 30 --camera-position 0,-7,5 --focal-point 0,0,0 --view-up 0,0,1 --background 0.02,0.02,0.03)
vtkfx_render_test(attenuation_vtk_formula ${attenuation_scene} --light positional:pos=-0.5,-0.5,1.2,attenuation=1,0,1,intensity=2)
vtkfx_render_test(attenuation_map_smooth ${attenuation_scene} --light positional:pos=-0.5,-0.5,1.2,attenuation-map=${d}/attenuation_smooth.png,attenuation-range=4,intensity=2)
