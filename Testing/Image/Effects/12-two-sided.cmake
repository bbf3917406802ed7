# Two-sided lighting (vtkFXTwoSidedLightingEffect): its values are checked
# against a CPU model in Unit/TestTwoSidedLightingEffect.cxx; these pin the pictures.
set(ts_scene --size ${s} --source mobius:resolution=128 --color 0.2,0.5,0.95 --specular 0.5 --specular-power 30 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --light directional:dir=-1,2,-3 --light positional:pos=-1.5,-1.5,-1,focal-point=0,0,0,cone-angle=60,color=0.5,0.6,1)
vtkfx_render_test(two_sided_pixel ${ts_scene} --effect two-sided:back-diffuse=1,0.55,0.15,back-specular=1,0.9,0.6,back-shininess=8)
vtkfx_render_test(two_sided_vertex ${ts_scene} --effect two-sided:mode=vertex,back-diffuse=1,0.55,0.15,back-specular=1,0.9,0.6,back-shininess=8)
vtkfx_render_test(two_sided_unlit --size ${s} --source mobius:resolution=128 --color 0.3,0.8,0.5 --lighting off --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --effect two-sided:back-diffuse=0.8,0.2,0.3 --background 0.05,0.05,0.1)
