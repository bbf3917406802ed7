# The ParaView plugin (Plugin/), in the ParaView environment (./vtkfx paraview setup; ./vtkfx
# test builds the plugin there first). Each effect drawn by pvbatch on one rank against its
# baseline, on two MPI ranks against the one-rank picture, and from a pvpython client of a
# two-rank pvserver; the properties set from Python; the effects under ParaView's light kit
# against vtkfx-render drawing the same geometry under the same lights (within 2 levels).
set(pv_env "${PROJECT_SOURCE_DIR}/Plugin/Environment/vtkfx-paraview-env.sh")
set(pv_run ${CMAKE_COMMAND} -E env "VTKFX_BUILD_DIR=${CMAKE_BINARY_DIR}" "${pv_env}" run)
set(pv_render "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_render.py")
set(pv_images "${CMAKE_BINARY_DIR}/Testing/Images")
# mpirun: a missing script leaves it waiting after rank 0 ends, so every run has a limit
set(pv_batch timeout 240 pvbatch)
set(pv_mpi timeout 240 mpirun -np 2 pvbatch)

# the scenes' geometry: one file in two pieces (vtkfx_paraview_scene.py says why)
set(pv_wedge "${CMAKE_BINARY_DIR}/Testing/ParaView/wedge.vtp")
set(pv_wedge_piece0 "${CMAKE_BINARY_DIR}/Testing/ParaView/wedge_piece0.vtp")
set(pv_body "${CMAKE_BINARY_DIR}/Testing/ParaView/body.vtp")
set(pv_atoms "${CMAKE_BINARY_DIR}/Testing/ParaView/atoms.pdb")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/ParaView")
add_test(NAME paraview.scene
  COMMAND ${pv_run} timeout 120 pvpython "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_scene.py"
    "${pv_wedge}" "${pv_wedge_piece0}" "${pv_body}" "${pv_atoms}")
set_tests_properties(paraview.scene PROPERTIES LABELS "paraview" FIXTURES_SETUP paraview_scene)

# name|representation|properties (NAME=VALUE&...)|-np 2 against -np 1: thresholds and reason
#   |vtkfx-render's --effect for the same|vtkfx-render's options for ParaView's own settings
# Opaque pictures: the defaults (2 levels). Each rank's mapper shifts its piece by the piece's
# own centre (VTK's vertex-buffer shift), so positions round a little differently than in one
# piece: measured 0-1 level at 0-1 pixel (ParaView's own Surface too). Translucent pictures are
# blended per rank, then in visibility order by IceT: not in one pass as on one rank.
set(pv_translucent_reason "IceT blends the two ranks' translucent images in visibility order, one rank blends every layer in one pass (measured 5 levels at most)")
# ParaView draws translucent geometry with depth peeling, 4 peels (its default)
set(pv_peeling "--pass&depth-peeling:peels=4")
set(pv_cases
  "toon|vtkfx Toon|ToonBands=3&ToonLit=1,0.6,0.2||toon:bands=3,lit=1,0.6,0.2|"
  "silhouette|vtkfx Silhouette|Opacity=0.5&SilhouetteExponent=1.5|PIXEL_TOLERANCE&6&REASON&${pv_translucent_reason}|silhouette:exponent=1.5|${pv_peeling}"
  "cutaway|vtkfx Cutaway|CutawayPlane=0,1,0,0.1&CutawayBackColor=0.9,0.3,0.2||cutaway:plane=0,1,0,0.1,back-color=0.9,0.3,0.2|"
  "two_sided|vtkfx Two Sided|TwoSidedBackDiffuse=0.2,0.5,1||two-sided:back-diffuse=0.2,0.5,1|"
  "skylight|vtkfx Skylight|SkylightUpper=0.6,0.8,1&SkylightLower=0.4,0.25,0.1||skylight:upper=0.6,0.8,1,lower=0.4,0.25,0.1|"
  "fresnel|vtkfx Fresnel|FresnelIndex=1.8&FresnelMode=exact||fresnel:index=1.8,mode=exact|"
  "translucent_surface|vtkfx Translucent Surface|TranslucentSurfaceSharpness=4||translucent-surface:sharpness=4|"
  "brushed_metal|vtkfx Brushed Metal|BrushedMetalRoughnessX=0.05&BrushedMetalAxis=0,1,0||brushed-metal:roughness-x=0.05,axis=0,1,0|")
set(pv_vs_render "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_vs_render.py")
foreach(case IN LISTS pv_cases)
  # fields between |, items of a field between &
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 representation)
  list(GET fields 2 properties)
  list(GET fields 3 np2)
  list(GET fields 4 render_effect)
  list(GET fields 5 render_args)
  string(REPLACE "&" ";" properties "${properties}")
  string(REPLACE "&" ";" np2 "${np2}")
  string(REPLACE "&" ";" render_args "${render_args}")
  set(sets)
  foreach(p IN LISTS properties)
    list(APPEND sets --set "${p}")
  endforeach()
  vtkfx_add_image_test(paraview_${name}
    COMMAND ${pv_run} ${pv_batch} "${pv_render}" --input "${pv_wedge}"
      --representation "${representation}" ${sets}
    BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
  # two ranks, each drawing its half of the sphere, composited by IceT: the same picture
  vtkfx_add_image_test(paraview_${name}_np2
    COMMAND ${pv_run} ${pv_mpi} "${pv_render}" --input "${pv_wedge}"
      --representation "${representation}" ${sets}
    BASELINE "${pv_images}/paraview_${name}.png"
    ${np2})
  set_tests_properties(image.paraview_${name} PROPERTIES
    LABELS "image;paraview" FIXTURES_SETUP paraview_${name} FIXTURES_REQUIRED paraview_scene)
  set_tests_properties(image.paraview_${name}_np2 PROPERTIES
    LABELS "image;paraview" FIXTURES_REQUIRED "paraview_${name};paraview_scene")
  # under ParaView's light kit (FXAA off), what vtkfx-render draws under the same lights
  set(render_options)
  foreach(a IN LISTS render_args)
    list(APPEND render_options --render-arg "${a}")
  endforeach()
  add_test(NAME paraview.lights.${name}
    COMMAND ${CMAKE_COMMAND} -E env "VTKFX_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "VTKFX_BUILD_DIR=${CMAKE_BINARY_DIR}" /usr/bin/python3 "${pv_vs_render}" ${name} "${pv_wedge}"
      --representation "${representation}" ${sets} --effect "${render_effect}" ${render_options}
      --pixel-tolerance 2)
  set_tests_properties(paraview.lights.${name} PROPERTIES
    LABELS "paraview" FIXTURES_REQUIRED paraview_scene TIMEOUT 300)
endforeach()

# A pvpython client of a two-rank pvserver (loopback), both loading the plugin: the same
# pictures as -np 2 pvbatch draws.
set(pv_client_server "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_client_server.sh")
vtkfx_add_image_test(paraview_toon_client_server
  COMMAND ${pv_run} "${pv_client_server}" "${pv_render}" --input "${pv_wedge}"
    --representation "vtkfx Toon" --set ToonBands=3 --set ToonLit=1,0.6,0.2
  BASELINE "${pv_images}/paraview_toon.png")
vtkfx_add_image_test(paraview_silhouette_client_server
  COMMAND ${pv_run} "${pv_client_server}" "${pv_render}" --input "${pv_wedge}"
    --representation "vtkfx Silhouette" --set Opacity=0.5 --set SilhouetteExponent=1.5
  BASELINE "${pv_images}/paraview_silhouette.png"
  PIXEL_TOLERANCE 6 REASON "${pv_translucent_reason}")
set_tests_properties(image.paraview_toon_client_server PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED "paraview_toon;paraview_scene")
set_tests_properties(image.paraview_silhouette_client_server PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED "paraview_silhouette;paraview_scene")

# The properties from Python: what reaches the effect, refusals named by property, mending.
add_test(NAME paraview.properties_from_python
  COMMAND ${pv_run} timeout 240 pvpython "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_properties.py"
    "${pv_wedge}" "${CMAKE_BINARY_DIR}/paraview/vtkfxParaView/vtkfxParaView.xml")
# the refusal's one line names the representation type, the property and the parameter
set_tests_properties(paraview.properties_from_python PROPERTIES
  LABELS "paraview" FIXTURES_REQUIRED paraview_scene
  PASS_REGULAR_EXPRESSION "vtkfx Shader Debug: show=texcoord: the mesh has no point texture coordinates; drawn without the effect.*vtkfx Toon: property ToonBands \\(toon:bands\\): [^\n]*100[^\n]*drawn without the effect.*vtkfx Render View: property OrderIndependentMethod: 'bogus' \\(valid: paraview, [^)]*lists, auto\\).*vtkfx Translucent Body: needs the vtkfx Render View[^\n]*drawn without the effect.*vtkfx: properties: all checks passed")

# The example pipeline (Examples/ParaView, in the gallery), on two ranks as the gallery draws it.
vtkfx_add_image_test(paraview_example_effects
  COMMAND ${pv_run} ${pv_mpi} "${PROJECT_SOURCE_DIR}/Examples/ParaView/ParaViewEffects.py"
    --data "${PROJECT_SOURCE_DIR}/Data"
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set_tests_properties(image.paraview_example_effects PROPERTIES LABELS "image;paraview")
vtkfx_add_image_test(paraview_example_outlines
  COMMAND ${pv_run} ${pv_mpi} "${PROJECT_SOURCE_DIR}/Examples/ParaView/ParaViewOutlines.py"
    --data "${PROJECT_SOURCE_DIR}/Data"
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set_tests_properties(image.paraview_example_outlines PROPERTIES LABELS "image;paraview")
vtkfx_add_image_test(paraview_example_spheres
  COMMAND ${pv_run} ${pv_batch} "${PROJECT_SOURCE_DIR}/Examples/ParaView/ParaViewSpheres.py"
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set_tests_properties(image.paraview_example_spheres PROPERTIES LABELS "image;paraview")

# The vtkfx Render View's translucency (vtkFXRenderView: vtkFXOrderIndependentPass on every
# rank, IceT composites): three overlapping translucent spheres, one rank against baselines,
# two ranks against one. Triangles that cross the boundary between the ranks' regions are
# redistributed whole, so near that boundary IceT's visibility order between the two pictures
# is wrong for some pixels: measured 1644 pixels over 2 levels (RMS 0.95) for the per-pixel
# lists, ParaView's own translucency 1688; weighted blending adds a seam there (its sums per
# rank are not one sum over all layers): 2145 pixels, RMS 2.3.
set(pv_spheres "${CMAKE_BINARY_DIR}/Testing/ParaView/spheres.vtp")
add_test(NAME paraview.scene_spheres
  COMMAND ${pv_run} timeout 120 pvpython "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_spheres.py"
    "${pv_spheres}")
set_tests_properties(paraview.scene_spheres PROPERTIES LABELS "paraview" FIXTURES_SETUP paraview_spheres)
set(pv_oit "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_oit.py")
foreach(method IN ITEMS lists weighted)
  vtkfx_add_image_test(paraview_oit_${method}
    COMMAND ${pv_run} ${pv_batch} "${pv_oit}" --input "${pv_spheres}" --method ${method}
    BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
  set_tests_properties(image.paraview_oit_${method} PROPERTIES
    LABELS "image;paraview" FIXTURES_SETUP paraview_oit_${method} FIXTURES_REQUIRED paraview_spheres)
endforeach()
# auto: the spheres' colours differ where they overlap, so the lists (their picture), every frame
vtkfx_add_image_test(paraview_oit_auto
  COMMAND ${pv_run} ${pv_batch} "${pv_oit}" --input "${pv_spheres}" --method auto
  BASELINE "${pv_images}/paraview_oit_lists.png")
set_tests_properties(image.paraview_oit_auto PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED "paraview_spheres;paraview_oit_lists")
vtkfx_add_image_test(paraview_oit_lists_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_oit}" --input "${pv_spheres}" --method lists
  BASELINE "${pv_images}/paraview_oit_lists.png"
  MAX_BAD_PIXELS 2500 MAX_RMS 1.5
  REASON "triangles crossing the ranks' boundary: IceT's visibility order is wrong near it (measured 1644 pixels, RMS 0.95)")
vtkfx_add_image_test(paraview_oit_weighted_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_oit}" --input "${pv_spheres}" --method weighted
  BASELINE "${pv_images}/paraview_oit_weighted.png"
  MAX_BAD_PIXELS 3000 MAX_RMS 3
  REASON "the ranks' boundary as for lists, and weighted sums per rank: a seam (measured 2145 pixels, RMS 2.3)")
foreach(method IN ITEMS lists weighted)
  set_tests_properties(image.paraview_oit_${method}_np2 PROPERTIES
    LABELS "image;paraview" FIXTURES_REQUIRED "paraview_oit_${method};paraview_spheres")
endforeach()

# The vtkfx Render View's outlines (vtkFXOutlinePass after IceT's compositing): the wedge on one
# rank against a baseline, on two against one, and a look for seams where the two ranks' pieces
# meet (vtkfx_paraview_seams.py: no outline pixel on two ranks that one rank has not, while rank
# 0's piece alone has its own edges at the cut). With translucent geometry on two ranks ParaView
# composites without depth: the view says so and draws without outlines.
set(pv_outline "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_outline.py")
vtkfx_add_image_test(paraview_outline
  COMMAND ${pv_run} ${pv_batch} "${pv_outline}" --input "${pv_wedge}"
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
vtkfx_add_image_test(paraview_outline_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_outline}" --input "${pv_wedge}"
  BASELINE "${pv_images}/paraview_outline.png"
  PIXEL_TOLERANCE 6
  REASON "each rank's vertex-buffer shift moves depths by a rounding step, and the outline's antialiased edge with them (measured 5 levels at 2 pixels)")
# a pvpython client of a two-rank pvserver that renders remotely: the outline on the server
vtkfx_add_image_test(paraview_outline_client_server
  COMMAND ${pv_run} "${pv_client_server}" "${pv_outline}" --input "${pv_wedge}"
  BASELINE "${pv_images}/paraview_outline.png"
  PIXEL_TOLERANCE 6 REASON "two ranks, as paraview_outline_np2 (measured 5 levels at 2 pixels)")
add_test(NAME paraview.outline_piece0
  COMMAND ${pv_run} ${pv_batch} "${pv_outline}" --input "${pv_wedge_piece0}"
    --output "${pv_images}/paraview_outline_piece0.png")
add_test(NAME paraview.outline_seams
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_seams.py"
    "${pv_images}/paraview_outline.png" "${pv_images}/paraview_outline_np2.png"
    "${pv_images}/paraview_outline_piece0.png")
add_test(NAME paraview.outline_translucent_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_outline}" --input "${pv_wedge}" --opacity 0.5
    --output "${pv_images}/paraview_outline_translucent_np2.png")
set_tests_properties(image.paraview_outline PROPERTIES
  LABELS "image;paraview" FIXTURES_SETUP paraview_outline FIXTURES_REQUIRED paraview_scene)
set_tests_properties(image.paraview_outline_np2 PROPERTIES
  LABELS "image;paraview" FIXTURES_SETUP paraview_outline_np2
  FIXTURES_REQUIRED "paraview_outline;paraview_scene")
set_tests_properties(image.paraview_outline_client_server PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED "paraview_outline;paraview_scene")
set_tests_properties(paraview.outline_piece0 PROPERTIES
  LABELS "paraview" FIXTURES_SETUP paraview_outline_piece0 FIXTURES_REQUIRED paraview_scene)
set_tests_properties(paraview.outline_seams PROPERTIES LABELS "paraview"
  FIXTURES_REQUIRED "paraview_outline;paraview_outline_np2;paraview_outline_piece0")
set_tests_properties(paraview.outline_translucent_np2 PROPERTIES
  LABELS "paraview" FIXTURES_REQUIRED paraview_scene
  PASS_REGULAR_EXPRESSION "vtkfx Render View: property OutlineWidth: outlines need the composited depth[^\n]*drawn without outlines")

# The vtkfx Translucent Body in the vtkfx Render View (vtkFXBodyThicknessPass before the
# translucent technique): the closed sphere on one rank against a baseline, and against
# vtkfx-render drawing it under ParaView's lights, with ParaView's depth peeling and with the
# per-pixel lists. On two ranks each rank's piece is open: refused with one error.
set(pv_body_sets --representation "vtkfx Translucent Body" --set TranslucentBodySigma=2
  --view vtkfxRenderView)
vtkfx_add_image_test(paraview_translucent_body
  COMMAND ${pv_run} ${pv_batch} "${pv_render}" --input "${pv_body}" ${pv_body_sets}
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set_tests_properties(image.paraview_translucent_body PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED paraview_scene)
foreach(method IN ITEMS paraview lists)
  if(method STREQUAL "paraview")
    set(render_pass --render-arg --pass --render-arg depth-peeling:peels=4)
  else()
    set(render_pass --render-arg --pass --render-arg oit:method=lists)
  endif()
  add_test(NAME paraview.lights.translucent_body_${method}
    COMMAND ${CMAKE_COMMAND} -E env "VTKFX_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "VTKFX_BUILD_DIR=${CMAKE_BINARY_DIR}" /usr/bin/python3 "${pv_vs_render}"
      translucent_body_${method} "${pv_body}" ${pv_body_sets}
      --view-set OrderIndependentMethod=${method} --effect translucent-body:sigma=2
      ${render_pass} --pixel-tolerance 2)
  set_tests_properties(paraview.lights.translucent_body_${method} PROPERTIES
    LABELS "paraview" FIXTURES_REQUIRED paraview_scene TIMEOUT 300)
endforeach()
add_test(NAME paraview.translucent_body_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_render}" --input "${pv_body}" ${pv_body_sets}
    --output "${pv_images}/paraview_translucent_body_np2.png")
set_tests_properties(paraview.translucent_body_np2 PROPERTIES
  LABELS "paraview" FIXTURES_REQUIRED paraview_scene
  PASS_REGULAR_EXPRESSION "vtkfx Translucent Body: a body's thickness is the path through the whole body, and on several ranks[^\n]*drawn without the effect")

# vtkfx Sphere Impostors (vtkFXSphereImpostorRepresentation) and vtkfx Sphere Shadows on a plane
# under them: 16 atoms of a PDB file over a plane, on one rank against a baseline and against
# vtkfx-render drawing the same file under ParaView's lights; the impostors alone on two ranks
# against one (each sphere writes its depth: IceT composites them by depth); the atoms and the
# plane split in space across two ranks (--split) against the same split on one rank: every
# rank's spheres gathered into each rank's shadows. Measured with each rank's own spheres only
# (a probe, not kept): 153 pixels up to 195 levels off, the shadows of the other rank's spheres.
set(pv_spheres_script "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_sphere_shadows.py")
vtkfx_add_image_test(paraview_sphere_shadows
  COMMAND ${pv_run} ${pv_batch} "${pv_spheres_script}" --input "${pv_atoms}"
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
add_test(NAME paraview.lights.sphere_shadows
  COMMAND ${CMAKE_COMMAND} -E env "VTKFX_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "VTKFX_BUILD_DIR=${CMAKE_BINARY_DIR}" /usr/bin/python3
    "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_sphere_shadows_check.py" "${pv_atoms}"
    --pixel-tolerance 2)
vtkfx_add_image_test(paraview_sphere_impostors
  COMMAND ${pv_run} ${pv_batch} "${pv_spheres_script}" --input "${pv_atoms}" --ground Surface
  BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
vtkfx_add_image_test(paraview_sphere_impostors_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_spheres_script}" --input "${pv_atoms}" --ground Surface
  BASELINE "${pv_images}/paraview_sphere_impostors.png")
add_test(NAME paraview.sphere_shadows_split
  COMMAND ${pv_run} ${pv_batch} "${pv_spheres_script}" --input "${pv_atoms}" --split
    --output "${pv_images}/paraview_sphere_shadows_split.png")
vtkfx_add_image_test(paraview_sphere_shadows_split_np2
  COMMAND ${pv_run} ${pv_mpi} "${pv_spheres_script}" --input "${pv_atoms}" --split
  BASELINE "${pv_images}/paraview_sphere_shadows_split.png")
set_tests_properties(image.paraview_sphere_shadows paraview.lights.sphere_shadows
  PROPERTIES LABELS "paraview" FIXTURES_REQUIRED paraview_scene TIMEOUT 300)
set_tests_properties(image.paraview_sphere_shadows PROPERTIES LABELS "image;paraview")
set_tests_properties(image.paraview_sphere_impostors PROPERTIES
  LABELS "image;paraview" FIXTURES_SETUP paraview_sphere_impostors FIXTURES_REQUIRED paraview_scene)
set_tests_properties(image.paraview_sphere_impostors_np2 PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED "paraview_sphere_impostors;paraview_scene")
set_tests_properties(paraview.sphere_shadows_split PROPERTIES
  LABELS "paraview" FIXTURES_SETUP paraview_sphere_shadows_split FIXTURES_REQUIRED paraview_scene)
set_tests_properties(image.paraview_sphere_shadows_split_np2 PROPERTIES
  LABELS "image;paraview" FIXTURES_REQUIRED "paraview_sphere_shadows_split;paraview_scene")
