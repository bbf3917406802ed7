# The ParaView plugin (Plugin/), in the ParaView environment (./vtkfx paraview setup; ./vtkfx
# test builds the plugin there first). Each effect drawn by pvbatch on one rank against its
# baseline, on two MPI ranks against the one-rank picture, and from a pvpython client of a
# two-rank pvserver; the properties set from Python; the effects under ParaView's light kit
# against vtkfx-render drawing the same geometry under the same lights.
set(pv_env "${PROJECT_SOURCE_DIR}/Plugin/Environment/vtkfx-paraview-env.sh")
set(pv_run ${CMAKE_COMMAND} -E env "VTKFX_BUILD_DIR=${CMAKE_BINARY_DIR}" "${pv_env}" run)
set(pv_render "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_render.py")
set(pv_images "${CMAKE_BINARY_DIR}/Testing/Images")
# mpirun: a missing script leaves it waiting after rank 0 ends, so every run has a limit
set(pv_batch timeout 240 pvbatch)
set(pv_mpi timeout 240 mpirun -np 2 pvbatch)

# the scenes' geometry: one file in two pieces (vtkfx_paraview_scene.py says why)
set(pv_wedge "${CMAKE_BINARY_DIR}/Testing/ParaView/wedge.vtp")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/ParaView")
add_test(NAME paraview.scene
  COMMAND ${pv_run} timeout 120 pvpython "${CMAKE_CURRENT_LIST_DIR}/vtkfx_paraview_scene.py" "${pv_wedge}")
set_tests_properties(paraview.scene PROPERTIES LABELS "paraview" FIXTURES_SETUP paraview_scene)

# name|representation|properties (NAME=VALUE;...)|-np 2 against -np 1: thresholds and reason.
# Each rank's mapper shifts its piece by the piece's own centre (VTK's vertex-buffer shift),
# so positions round a little differently than in one piece: ParaView's own Surface differs
# by 1 level at 1 pixel in this scene. Thresholds (toon's highlights, two-sided's front/back
# test at grazing angles) turn that into a few whole pixels. Translucent pictures are blended
# per rank, then in visibility order by IceT: not in one pass as on one rank.
set(pv_flip_reason "thresholds flip where the two ranks' pieces round positions differently")
set(pv_cases
  "toon|vtkfx Toon|ToonBands=3&ToonLit=1,0.6,0.2|MAX_BAD_PIXELS&20&REASON&${pv_flip_reason}"
  "silhouette|vtkfx Silhouette|Opacity=0.5&SilhouetteExponent=1.5|PIXEL_TOLERANCE&12&REASON&IceT blends the two ranks' translucent images in visibility order, one rank blends every layer in one pass (measured 11 levels at most)"
  "cutaway|vtkfx Cutaway|CutawayPlane=0,1,0,0.1&CutawayBackColor=0.9,0.3,0.2|MAX_BAD_PIXELS&60&REASON&${pv_flip_reason}"
  "two_sided|vtkfx Two Sided|TwoSidedBackDiffuse=0.2,0.5,1|MAX_BAD_PIXELS&120&REASON&${pv_flip_reason}"
  "skylight|vtkfx Skylight|SkylightUpper=0.6,0.8,1&SkylightLower=0.4,0.25,0.1|"
  "fresnel|vtkfx Fresnel|FresnelIndex=1.8&FresnelMode=exact|"
  "translucent_surface|vtkfx Translucent Surface|TranslucentSurfaceSharpness=4|"
  "brushed_metal|vtkfx Brushed Metal|BrushedMetalRoughnessX=0.05&BrushedMetalAxis=0,1,0|")
foreach(case IN LISTS pv_cases)
  # fields between |, items of a field between &
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 representation)
  list(GET fields 2 properties)
  list(GET fields 3 np2)
  string(REPLACE "&" ";" properties "${properties}")
  string(REPLACE "&" ";" np2 "${np2}")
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
endforeach()
