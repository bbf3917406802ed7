# Baseline-image tests, one line each: vtkfx_render_test(<name> <vtkfx-render args>...).
# Default thresholds (Testing/CMake: PIXEL_TOLERANCE 2, MAX_BAD_PIXELS 0) hold
# unless a line says otherwise, with its reason.
set(s 256,256) # baseline size: small files, quick to render

vtkfx_render_test(sphere_lit --size ${s} --source sphere:resolution=64 --color 1,0.5,0.3 --specular 0.5 --specular-power 20)
vtkfx_render_test(sphere_unlit --size ${s} --source sphere:resolution=64 --color 0.2,0.6,1 --lighting off --background 1,1,1)
vtkfx_render_test(cube_parallel_front_culled --size ${s} --source cube:size=1,2,1 --culling front --color 0.9,0.9,0.3 --camera-position 3,2,4 --focal-point 0,0,0 --parallel-scale 1.5)
vtkfx_render_test(translucent_default_oit --size ${s} --source torus --color 1,0.3,0.2 --opacity 0.5 --source sphere:radius=0.9,resolution=48 --color 0.2,0.5,1 --opacity 0.5 --camera-position 0,-4,5 --focal-point 0,0,0)
vtkfx_render_test(translucent_depth_peeling --size ${s} --source torus --color 1,0.3,0.2 --opacity 0.5 --source sphere:radius=0.9,resolution=48 --color 0.2,0.5,1 --opacity 0.5 --camera-position 0,-4,5 --focal-point 0,0,0 --pass depth-peeling:peels=16)
vtkfx_render_test(lights_directional_positional --size ${s} --source klein:resolution=96 --color 0.8,0.8,0.8 --specular 0.6 --specular-power 40 --light directional:dir=1,-1,-1,color=1,0.8,0.6 --light positional:pos=0,0,12,focal-point=0,0,0,cone-angle=20,color=0.4,0.6,1 --background 0.05,0.05,0.1)
vtkfx_render_test(mobius_two_sided --size ${s} --source mobius:resolution=128 --color 0.3,0.9,0.5 --camera-position 2,-3,2 --focal-point 0,0,0 --view-up 0,0,1)
vtkfx_render_test(plane_view_angle --size 320,200 --source plane:size=2,resolution=8 --color 0.7,0.7,0.7 --camera-position 0,-1,2 --focal-point 0,0,0 --view-angle 80 --background 0.3,0.1,0.1)

# Datasets of Data/, read through --input.
set(d "${PROJECT_SOURCE_DIR}/Data")
vtkfx_render_test(input_cad_part --size ${s} --input ${d}/cad_part.vtp --color 0.75,0.78,0.82 --specular 0.4 --specular-power 40 --camera-position 3,-4,3 --focal-point 0,0,0.6 --view-up 0,0,1 --background 0.95,0.95,0.92)
vtkfx_render_test(input_nested_isosurfaces --size ${s} --input ${d}/nested_isosurfaces.vtp --color 0.3,0.6,1 --opacity 0.35 --pass depth-peeling:peels=12 --background 1,1,1)
vtkfx_render_test(input_trefoil_tube --size ${s} --input ${d}/trefoil_tube.vtp --color 0.85,0.7,0.3 --specular 0.4 --specular-power 30)

# Example pipelines of Examples/.
vtkfx_example_test(example_headless_sphere HeadlessSphere)
vtkfx_example_test(example_translucent_isosurfaces TranslucentIsosurfaces --data ${d})
vtkfx_example_test(example_cad_part_edges CadPartEdges --data ${d})
vtkfx_example_test(example_float_readback FloatReadback)

# The committed datasets still match what their generator makes.
add_test(NAME data.matches_generators COMMAND vtkfx-make-data --check ${d})
set_tests_properties(data.matches_generators PROPERTIES LABELS "data")

# Silhouette enhancement (Module/Effects/vtkFXSilhouetteEffect.h), both modes, lit and unlit,
# with VTK's default translucency and with depth peeling.
vtkfx_render_test(silhouette_fragment --size ${s} --input ${d}/jellyfish.vtp --color 0.55,0.75,1 --opacity 0.15 --lighting off --effect silhouette --camera-position 0,-4,1.2 --focal-point 0,0,-0.5 --view-up 0,0,1 --background 0.02,0.05,0.15)
vtkfx_render_test(silhouette_vertex --size ${s} --source sphere:resolution=10 --color 1,0.6,0.2 --opacity 0.2 --lighting off --effect silhouette:mode=vertex --culling back --background 0.05,0.05,0.1)
vtkfx_render_test(silhouette_lit_depth_peeling --size ${s} --input ${d}/trefoil_tube.vtp --color 0.3,0.8,0.6 --opacity 0.2 --specular 0.4 --specular-power 30 --effect silhouette:exponent=2 --pass depth-peeling:peels=8)
vtkfx_example_test(example_silhouette_jellyfish SilhouetteJellyfish --data ${d})
vtkfx_render_test(silhouette_exponents --size 384,160 --source sphere:resolution=64,center=-1.1,0,0 --color 0.3,0.8,0.6 --opacity 0.12 --lighting off --effect silhouette:exponent=0.25 --culling back --source sphere:resolution=64 --color 0.3,0.8,0.6 --opacity 0.12 --lighting off --effect silhouette:exponent=1 --culling back --source sphere:resolution=64,center=1.1,0,0 --color 0.3,0.8,0.6 --opacity 0.12 --lighting off --effect silhouette:exponent=4 --culling back --background 0.05,0.05,0.1)

# Order-independent translucency (vtkFXOrderIndependentPass.h and each method's pass), one test a method,
# on the nested isosurfaces with an opaque sphere inside.
set(oit_scene --size ${s} --input ${d}/nested_isosurfaces.vtp --color 0.3,0.6,1 --opacity 0.3 --source sphere:radius=0.1,center=0.3,0.15,0.05 --color 1,0.8,0.2 --background 0.1,0.1,0.12)
foreach(method additive multiplicative book peeling)
  vtkfx_render_test(oit_${method} ${oit_scene} --pass oit:method=${method})
endforeach()
foreach(weight 0 7 8 9 10)
  vtkfx_render_test(oit_weighted_w${weight} ${oit_scene} --pass oit:method=weighted,weight=${weight})
endforeach()
vtkfx_example_test(example_order_independent_methods OrderIndependentMethods --data ${d})
vtkfx_render_test(oit_lists ${oit_scene} --pass oit:method=lists)
# "exact" is the former name of "lists": the same picture.
vtkfx_add_image_test(oit_exact_is_lists BASELINE "${vtkfx_baselines}/oit_lists.png"
  COMMAND "$<TARGET_FILE:vtkfx-render>" ${oit_scene} --pass oit:method=exact)

# Two-sided lighting (vtkFXTwoSidedLightingEffect): its values are checked
# against a CPU model in Unit/TestTwoSidedLightingEffect.cxx; these pin the pictures.
set(ts_scene --size ${s} --source mobius:resolution=128 --color 0.2,0.5,0.95 --specular 0.5 --specular-power 30 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --light directional:dir=-1,2,-3 --light positional:pos=-1.5,-1.5,-1,focal-point=0,0,0,cone-angle=60,color=0.5,0.6,1)
vtkfx_render_test(two_sided_pixel ${ts_scene} --effect two-sided:back-diffuse=1,0.55,0.15,back-specular=1,0.9,0.6,back-shininess=8)
vtkfx_render_test(two_sided_vertex ${ts_scene} --effect two-sided:mode=vertex,back-diffuse=1,0.55,0.15,back-specular=1,0.9,0.6,back-shininess=8)
vtkfx_render_test(two_sided_unlit --size ${s} --source mobius:resolution=128 --color 0.3,0.8,0.5 --lighting off --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --effect two-sided:back-diffuse=0.8,0.2,0.3 --background 0.05,0.05,0.1)
vtkfx_example_test(example_two_sided_mobius TwoSidedMobius)

# Skylight (vtkFXSkylightEffect): its values are checked against a Monte-Carlo
# integral of the sky in Unit/TestSkylightEffect.cxx; these pin the pictures.
set(sky_scene --size ${s} --source torus:resolution=96 --color 0.9,0.85,0.8 --camera-position 0,-6,3.3 --focal-point 0,0,0 --view-up 0,0,1 --background 0.05,0.05,0.08)
set(sky --effect skylight:upper=0.45,0.65,1,lower=0.45,0.3,0.1,up=0,0,1)
vtkfx_render_test(skylight_unlit ${sky_scene} --lighting off ${sky})
vtkfx_render_test(skylight_vertex --size ${s} --source sphere:resolution=12 --color 0.9,0.85,0.8 --lighting off --camera-position 0,-4,1 --focal-point 0,0,0 --view-up 0,0,1 --effect skylight:upper=0.45,0.65,1,lower=0.45,0.3,0.1,up=0,0,1,mode=vertex)
vtkfx_render_test(skylight_lit ${sky_scene} --specular 0.4 --specular-power 30 --light directional:dir=1,0.5,-0.6,color=1,0.9,0.7,intensity=0.6 --effect skylight:upper=0.25,0.35,0.55,lower=0.2,0.13,0.05,up=0,0,1)
vtkfx_example_test(example_skylit_terrain SkylitTerrain)

# Fresnel highlights (vtkFXFresnelEffect): checked against the Fresnel
# equations in Unit/TestFresnelEffect.cxx; these pin the pictures. A torus
# lit from the front (its head-on highlight fades to F = 4 %) and from behind
# (the rims catch the light at grazing angles).
set(fresnel_scene --size ${s} --source torus:resolution=96 --color 0.15,0.25,0.45 --specular 1 --specular-power 10 --light directional:dir=0.3,1,-0.5,intensity=0.5 --light directional:dir=0,-1,-0.15,intensity=3 --camera-position 0,-6,1 --focal-point 0,0,0 --view-up 0,0,1 --background 0.02,0.02,0.04)
vtkfx_render_test(fresnel_schlick ${fresnel_scene} --effect fresnel)
vtkfx_render_test(fresnel_exact ${fresnel_scene} --effect fresnel:mode=exact,index=1.33)
vtkfx_render_test(fresnel_opacity ${fresnel_scene} --opacity 0.3 --effect fresnel:mode=exact,opacity=1 --pass oit:method=lists)
vtkfx_example_test(example_fresnel_glass FresnelGlass --data ${d})

# Translucent surfaces (vtkFXTranslucentSurfaceEffect): checked against a CPU
# model in Unit/TestTranslucentSurfaceEffect.cxx; these pin the pictures. A
# Moebius strip, one-sided, so one light is in front of some of it and behind
# the rest.
set(ts_shell --size ${s} --source mobius:resolution=128 --color 0.3,0.6,0.2 --ambient 0.2 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --light directional:dir=-1,2,-3 --background 0.05,0.05,0.08)
vtkfx_render_test(translucent_surface ${ts_shell} --effect translucent-surface:diffuse=0.4,0.8,0.2,forward=1,0.9,0.5,sharpness=8)
vtkfx_render_test(translucent_surface_two_sided ${ts_shell} --effect two-sided:back-diffuse=0.9,0.7,0.2 --effect translucent-surface:diffuse=0.4,0.8,0.2,forward=0,0,0)
vtkfx_example_test(example_translucent_leaf TranslucentLeaf)

# Brushed metal (vtkFXBrushedMetalEffect): checked against Ward's model in
# Unit/TestBrushedMetalEffect.cxx; these pin the pictures.
set(bm_scene --size ${s} --source sphere:resolution=96 --color 0.62,0.64,0.68 --ambient 0.1 --diffuse 0.35 --specular 0.9 --light directional:dir=-1,1,-1 --light directional:dir=1,0.5,0.2,intensity=0.5 --camera-position 0.5,-3,1 --focal-point 0,0,0 --view-up 0,0,1 --background 0.15,0.16,0.18)
vtkfx_render_test(brushed_metal_axis ${bm_scene} --effect brushed-metal:roughness-x=0.08,roughness-y=0.5,axis=0,0,1)
vtkfx_render_test(brushed_metal_isotropic ${bm_scene} --effect brushed-metal:roughness-x=0.25,roughness-y=0.25)
vtkfx_example_test(example_brushed_metal_part BrushedMetalPart --data ${d})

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
vtkfx_example_test(example_translucent_organ TranslucentOrgan --data ${d})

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
vtkfx_example_test(example_toon_creature ToonCreature)
vtkfx_example_test(example_toon_machine_part ToonMachinePart --data ${d})

# Cutaways (vtkFXCutawayEffect): which pixels survive, and front, back and cap, are checked
# against the analytic sphere in Unit/TestCutawayEffect.cxx; these pin the pictures.
vtkfx_render_test(cutaway_plane_caps --size ${s} --source sphere:resolution=96 --color 0.3,0.6,1 --specular 0.3 --specular-power 20 --effect cutaway:plane=0,1,0,0.1,cap=1,0.8,0.3,hatch=8 --camera-position 1,2,3 --focal-point 0,0,0)
vtkfx_render_test(cutaway_box_world_back --size ${s} --input ${d}/trefoil_tube.vtp --color 0.85,0.7,0.3 --effect cutaway:plane=0,0,1,0,space=world,back-color=0.3,0.5,0.9 --camera-position 3,-6,16 --focal-point 0,0,0 --background 0.05,0.05,0.1)
vtkfx_render_test(cutaway_spheres_cad --size ${s} --input ${d}/cad_part.vtp --color 0.7,0.7,0.75 --effect cutaway:sphere=0.4,0.4,0.4,0.55,-0.3,-0.3,0.5,0.3,cap=0.9,0.3,0.2 --camera-position 4,3,5 --focal-point 0,0,0)
vtkfx_render_test(cutaway_depth_peeling --size ${s} --input ${d}/nested_isosurfaces.vtp --color 0.3,0.6,1 --opacity 0.35 --effect cutaway:plane=0,0,1,0,space=world --pass depth-peeling:peels=8 --camera-position 1,1.3,2.6 --focal-point 0,0,0 --background 0.1,0.1,0.12)
vtkfx_example_test(example_cutaway_shells CutawayShells)

# Sphere impostors (vtkFXSphereImpostorMapper): coverage, depth and lighting are checked against
# analytic spheres per pixel in Unit/TestSphereImpostorMapper.cxx; these pin the pictures. A
# random cloud intersecting itself, and a real molecule (pymol-data's peptide, element colours).
vtkfx_render_test(impostor_spheres --size ${s} --source spheres:count=400,seed=3,radius=0.08 --color 0.3,0.6,0.9 --specular 0.5 --specular-power 30 --camera-position 2,1.5,3.5 --focal-point 0,0,0)
vtkfx_render_test(impostor_pdb_peptide --size ${s} --input /usr/share/pymol/data/demo/pept.pdb --specular 0.4 --specular-power 30 --background 1,1,1)
vtkfx_example_test(example_protein_impostors ProteinImpostors)

# Planar shadows (vtkFXPlanarShadowPass): which ground pixels are shadowed, overlaps darkened
# once, is checked against a CPU ray caster in Unit/TestPlanarShadowPass.cxx; these pin the
# pictures: a point light over a torus half sunk in the ground, a low sun over the CAD part.
vtkfx_render_test(planar_shadow_point_light --size ${s} --source plane:size=6 --color 0.8,0.8,0.8 --source torus:ring-radius=1,cross-section-radius=0.3 --color 1,0.5,0.2 --source sphere:radius=0.5,center=1.5,1.5,0.5 --light positional:pos=3,4,8 --pass planar-shadow:plane=0,0,1,0 --camera-position 0,-8,6 --focal-point 0,0,0 --view-up 0,0,1)
vtkfx_render_test(planar_shadow_cad_directional --size ${s} --input ${d}/cad_part.vtp --color 0.55,0.62,0.75 --ambient 0.3 --specular 0.4 --specular-power 40 --source plane:size=6 --color 0.78,0.76,0.7 --ambient 0.3 --light directional:dir=3,1.2,-2.2 --pass planar-shadow:plane=0,0,1,0,color=0.1,0.1,0.25,opacity=0.6 --camera-position 3.5,-5,4 --focal-point 0,0,0.4 --view-up 0,0,1 --background 0.95,0.95,0.92)
vtkfx_example_test(example_cad_part_shadow CadPartShadow --data ${d})

# Soft shadows of spheres (vtkFXSphereShadowEffect): every receiver pixel is checked against the
# book's model over all spheres, and the model against a Monte-Carlo penumbra, in
# Unit/TestSphereShadowEffect.cxx; these pin the pictures: a random cloud over a floor under a
# sun of radius 0.04 rad, the peptide's atoms shadowing each other under a point light.
vtkfx_render_test(sphere_shadows_cloud --size ${s} --source plane:size=4,center=0,0,-0.8 --color 0.9,0.9,0.9 --effect sphere-shadows --source spheres:count=300,seed=2,radius=0.08,size=1.2 --color 0.3,0.6,0.9 --light directional:dir=-0.3,-0.2,-1,radius=0.04 --camera-position 0,-5,3 --focal-point 0,0,-0.3 --view-up 0,0,1)
vtkfx_render_test(sphere_shadows_peptide --size ${s} --input /usr/share/pymol/data/demo/pept.pdb --ambient 0.25 --specular 0.3 --specular-power 30 --effect sphere-shadows --light positional:pos=10,10,30,radius=2 --background 1,1,1)
vtkfx_example_test(example_protein_shadows ProteinShadows)
vtkfx_example_test(example_particle_cloud ParticleCloud)
