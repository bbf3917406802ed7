# vtkfx-viewer screenshots: the render view with one effect or pass set from the command line
# and its panel open, one a panel; and the controls of one panel (toon's, the richest: a slider,
# spin boxes, colour buttons, choice lists, numbers). Values are checked in TestViewer.cxx.
set(d "${PROJECT_SOURCE_DIR}/Data")
set(v --size 300,300)
vtkfx_viewer_test(silhouette ${v} --input ${d}/jellyfish.vtp --color 0.55,0.75,1 --opacity 0.15 --lighting off --effect silhouette:exponent=2 --camera-position 0,-4,1.2 --focal-point 0,0,-0.5 --view-up 0,0,1 --background 0.02,0.05,0.15 --panel silhouette)
vtkfx_viewer_test(two_sided ${v} --source mobius:resolution=128 --color 0.2,0.5,0.95 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --effect two-sided:back-diffuse=1,0.55,0.15 --panel two-sided)
vtkfx_viewer_test(toon ${v} --input ${d}/trefoil_tube.vtp --color 0.9,0.55,0.2 --effect toon:unlit=0.35,0.2,0.15,outline-method=hull,outline-width=3 --background 1,1,0.95 --panel toon)
vtkfx_viewer_test(cutaway ${v} --source sphere:resolution=96 --color 0.3,0.6,1 --effect cutaway:plane=0,1,0,0.1,cap=1,0.8,0.3,hatch=8 --camera-position 1,2,3 --focal-point 0,0,0 --panel cutaway)
vtkfx_viewer_test(skylight ${v} --source torus:resolution=96 --color 0.9,0.85,0.8 --lighting off --camera-position 0,-6,3.3 --focal-point 0,0,0 --view-up 0,0,1 --effect skylight:upper=0.45,0.65,1,lower=0.45,0.3,0.1,up=0,0,1 --panel skylight)
vtkfx_viewer_test(fresnel ${v} --source torus:resolution=96 --color 0.15,0.25,0.45 --specular 1 --specular-power 10 --light directional:dir=0.3,1,-0.5,intensity=0.5 --light directional:dir=0,-1,-0.15,intensity=3 --camera-position 0,-6,1 --focal-point 0,0,0 --view-up 0,0,1 --effect fresnel:mode=exact --panel fresnel)
vtkfx_viewer_test(translucent_surface ${v} --source mobius:resolution=128 --color 0.3,0.6,0.2 --ambient 0.2 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --light directional:dir=-1,2,-3 --effect translucent-surface:diffuse=0.4,0.8,0.2,forward=1,0.9,0.5,sharpness=8 --panel translucent-surface)
vtkfx_viewer_test(brushed_metal ${v} --source sphere:resolution=96 --color 0.62,0.64,0.68 --ambient 0.1 --diffuse 0.35 --specular 0.9 --light directional:dir=-1,1,-1 --camera-position 0.5,-3,1 --focal-point 0,0,0 --view-up 0,0,1 --effect brushed-metal:roughness-x=0.08,roughness-y=0.5,axis=0,0,1 --panel brushed-metal)
vtkfx_viewer_test(oit ${v} --input ${d}/nested_isosurfaces.vtp --color 0.3,0.6,1 --opacity 0.3 --pass oit:method=weighted,weight=8 --background 0.1,0.1,0.12 --panel oit)
vtkfx_viewer_test(outline ${v} --input ${d}/cad_part.vtp --color 0.8,0.8,0.8 --lighting off --camera-position 3,4,6 --focal-point 0,0,0 --pass outline:width=2,color=0.1,0.1,0.4 --background 1,1,1 --panel outline)
vtkfx_viewer_test(depth_peeling ${v} --source torus --color 1,0.3,0.2 --opacity 0.5 --source sphere:radius=0.9,resolution=48 --color 0.2,0.5,1 --opacity 0.5 --camera-position 0,-4,5 --focal-point 0,0,0 --pass depth-peeling:peels=16 --panel depth-peeling)
vtkfx_viewer_test(translucent_body ${v} --source torus:ring-radius=1,cross-section-radius=0.4,resolution=96 --color 0.85,0.35,0.25 --light directional:dir=-0.5,1,-0.6 --camera-position 0,-5,0.8 --focal-point 0,0,0 --view-up 0,0,1 --background 0.9,0.9,0.95 --effect translucent-body:sigma=2 --panel translucent-body)
vtkfx_viewer_panel_test(toon ${v} --input ${d}/trefoil_tube.vtp --effect toon:unlit=0.35,0.2,0.15,outline-method=hull,outline-width=3 --panel toon)
