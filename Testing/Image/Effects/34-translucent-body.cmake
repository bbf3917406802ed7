# Translucent bodies (vtkFXTranslucentBodyEffect, vtkFXBodyThicknessPass): the thickness is
# checked against analytic chords and a CPU ray caster in Unit/TestTranslucentBodyEffect.cxx and
# read back from the float output in Unit/TestRenderOptions.cxx; these pin the pictures. A torus
# seen nearly edge-on: rays through the hole cross the tube twice, which the two depths miss.
set(tb_torus --size ${s} --source torus:ring-radius=1,cross-section-radius=0.4,resolution=128 --camera-position 0,-5,0.8 --focal-point 0,0,0 --view-up 0,0,1)
vtkfx_render_test(translucent_body_exact ${tb_torus} --color 0,0,0 --lighting off --background 1,1,1 --effect translucent-body:sigma=1.5)
vtkfx_render_test(translucent_body_depth ${tb_torus} --color 0,0,0 --lighting off --background 1,1,1 --effect translucent-body:mode=depth,sigma=1.5)
vtkfx_render_test(translucent_body_lit ${tb_torus} --color 0.85,0.35,0.25 --specular 0.4 --specular-power 30 --light directional:dir=-0.5,1,-0.6 --background 0.9,0.9,0.95 --effect translucent-body:sigma=2 --pass oit:method=lists)
vtkfx_render_test(translucent_body_book --size ${s} --source sphere:resolution=96 --color 0.9,0.85,0.7 --light directional:dir=0.2,0.3,1,intensity=1.2 --light directional:dir=-1,-0.5,-1,intensity=0.5 --background 0.08,0.08,0.1 --effect translucent-body:mode=book,waxiness=0.3,translucent=1,0.5,0.3)
vtkfx_render_test(translucent_body_silhouette ${tb_torus} --color 0.2,0.5,0.9 --lighting off --background 1,1,1 --effect translucent-body:sigma=0.8 --effect silhouette:exponent=2)
# Cut by a cutaway sphere: the bite's thickness is what the cut keeps (caps black: unlit, they read back too)
vtkfx_render_test(translucent_body_cutaway ${tb_torus} --color 0,0,0 --lighting off --background 1,1,1 --effect cutaway:sphere=0.7,-0.6,0.1,0.55,space=world,cap=0,0,0 --effect translucent-body:sigma=1.5)
vtkfx_render_test(translucent_body_cutaway_lit ${tb_torus} --color 0.85,0.35,0.25 --specular 0.4 --specular-power 30 --light directional:dir=-0.5,1,-0.6 --background 0.9,0.9,0.95 --effect cutaway:sphere=0.7,-0.6,0.1,0.55,space=world,cap=0.95,0.8,0.6 --effect translucent-body:sigma=2 --pass oit:method=lists)
