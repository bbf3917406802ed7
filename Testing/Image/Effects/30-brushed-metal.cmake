# Brushed metal (vtkFXBrushedMetalEffect): checked against Ward's model in
# Unit/TestBrushedMetalEffect.cxx; these pin the pictures.
set(bm_scene --size ${s} --source sphere:resolution=96 --color 0.62,0.64,0.68 --ambient 0.1 --diffuse 0.35 --specular 0.9 --light directional:dir=-1,1,-1 --light directional:dir=1,0.5,0.2,intensity=0.5 --camera-position 0.5,-3,1 --focal-point 0,0,0 --view-up 0,0,1 --background 0.15,0.16,0.18)
vtkfx_render_test(brushed_metal_axis ${bm_scene} --effect brushed-metal:roughness-x=0.08,roughness-y=0.5,axis=0,0,1)
vtkfx_render_test(brushed_metal_isotropic ${bm_scene} --effect brushed-metal:roughness-x=0.25,roughness-y=0.25)
