# Skylight (vtkFXSkylightEffect): its values are checked against a Monte-Carlo
# integral of the sky in Unit/TestSkylightEffect.cxx; these pin the pictures.
set(sky_scene --size ${s} --source torus:resolution=96 --color 0.9,0.85,0.8 --camera-position 0,-6,3.3 --focal-point 0,0,0 --view-up 0,0,1 --background 0.05,0.05,0.08)
set(sky --effect skylight:upper=0.45,0.65,1,lower=0.45,0.3,0.1,up=0,0,1)
vtkfx_render_test(skylight_unlit ${sky_scene} --lighting off ${sky})
vtkfx_render_test(skylight_vertex --size ${s} --source sphere:resolution=12 --color 0.9,0.85,0.8 --lighting off --camera-position 0,-4,1 --focal-point 0,0,0 --view-up 0,0,1 --effect skylight:upper=0.45,0.65,1,lower=0.45,0.3,0.1,up=0,0,1,mode=vertex)
vtkfx_render_test(skylight_lit ${sky_scene} --specular 0.4 --specular-power 30 --light directional:dir=1,0.5,-0.6,color=1,0.9,0.7,intensity=0.6 --effect skylight:upper=0.25,0.35,0.55,lower=0.2,0.13,0.05,up=0,0,1)
