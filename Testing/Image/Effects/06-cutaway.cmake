# Cutaways (vtkFXCutawayEffect): which pixels survive, and front, back and cap, are checked
# against the analytic sphere in Unit/TestCutawayEffect.cxx; these pin the pictures.
vtkfx_render_test(cutaway_plane_caps --size ${s} --source sphere:resolution=96 --color 0.3,0.6,1 --specular 0.3 --specular-power 20 --effect cutaway:plane=0,1,0,0.1,cap=1,0.8,0.3,hatch=8 --camera-position 1,2,3 --focal-point 0,0,0)
vtkfx_render_test(cutaway_box_world_back --size ${s} --input ${d}/trefoil_tube.vtp --color 0.85,0.7,0.3 --effect cutaway:plane=0,0,1,0,space=world,back-color=0.3,0.5,0.9 --camera-position 3,-6,16 --focal-point 0,0,0 --background 0.05,0.05,0.1)
vtkfx_render_test(cutaway_spheres_cad --size ${s} --input ${d}/cad_part.vtp --color 0.7,0.7,0.75 --effect cutaway:sphere=0.4,0.4,0.4,0.55,-0.3,-0.3,0.5,0.3,cap=0.9,0.3,0.2 --camera-position 4,3,5 --focal-point 0,0,0)
vtkfx_render_test(cutaway_depth_peeling --size ${s} --input ${d}/nested_isosurfaces.vtp --color 0.3,0.6,1 --opacity 0.35 --effect cutaway:plane=0,0,1,0,space=world --pass depth-peeling:peels=8 --camera-position 1,1.3,2.6 --focal-point 0,0,0 --background 0.1,0.1,0.12)
