# Toon shading (vtkFXToonEffect) and screen-space outlines (vtkFXOutlinePass): values are
# checked against a CPU model in Unit/TestToonEffect.cxx and Unit/TestOutlinePass.cxx; these
# pin the pictures, one test an outline technique, on the self-occluding trefoil tube.
set(toon_scene --size ${s} --input ${d}/trefoil_tube.vtp --color 0.9,0.55,0.2 --light directional:dir=-1,-1.5,-2,color=1,0.95,0.9 --light positional:pos=2,-1,2,focal-point=0,0,0,cone-angle=40,color=0.6,0.7,1 --background 1,1,0.95)
vtkfx_render_test(toon_normal ${toon_scene} --effect toon:unlit=0.35,0.2,0.15)
vtkfx_render_test(toon_hull ${toon_scene} --effect toon:unlit=0.35,0.2,0.15,outline-method=hull,outline-width=3)
vtkfx_render_test(toon_hull_world ${toon_scene} --effect toon:unlit=0.35,0.2,0.15,outline-method=hull,outline-width=0.12,outline-units=world)
vtkfx_render_test(toon_screen ${toon_scene} --effect toon:unlit=0.35,0.2,0.15,outline-method=screen,outline-width=2)
vtkfx_render_test(toon_bands_ramp --size ${s} --source sphere:resolution=64 --light directional:dir=-1,-1,-2 --effect toon:ramp=0.1,0.1,0.3,0.3,0.3,0.6,0.5,0.6,0.9,0.9,0.95,1,threshold=0.2,specular=1,1,1,0.5 --background 1,1,1)
vtkfx_render_test(outline_pass_cad --size ${s} --input ${d}/cad_part.vtp --color 0.8,0.8,0.8 --lighting off --camera-position 3,4,6 --focal-point 0,0,0 --pass outline:width=2,color=0.1,0.1,0.4 --background 1,1,1)
