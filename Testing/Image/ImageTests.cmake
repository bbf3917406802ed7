# Baseline-image tests, one line each: vtkfx_render_test(<name> <vtkfx-render args>...).
# Default thresholds (Testing/CMake: PIXEL_TOLERANCE 2, MAX_BAD_PIXELS 0) hold
# unless a line says otherwise, with its reason.
set(s 256,256) # baseline size: small files, quick to render
# Real molecules: pymol-data's (Debian 12 and 13). Debian 14 (testing, the newer VTK) has no
# pymol-data: there the pictures of molecules are left out, and configuring says so.
set(vtkfx_molecules /usr/share/pymol/data/demo)
set(vtkfx_have_molecules ON)
if(NOT EXISTS "${vtkfx_molecules}/pept.pdb")
  set(vtkfx_have_molecules OFF)
  message(STATUS "vtkfx: no ${vtkfx_molecules} (pymol-data): the molecules' pictures are left out")
endif()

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

# The committed datasets still match what their generator makes.
add_test(NAME data.matches_generators COMMAND vtkfx-make-data --check ${d})
set_tests_properties(data.matches_generators PROPERTIES LABELS "data")

# Each effect's and pass's own image tests, one file each, named after its book chapter
# (Effects/09-silhouette.cmake): a new effect adds its file and edits no list.
file(GLOB vtkfx_effect_image_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/Effects/*.cmake")
foreach(file IN LISTS vtkfx_effect_image_tests)
  include("${file}")
endforeach()

# Every example pipeline (Examples/NAME.cxx) against its baseline example_<name in snake case>
# (Examples/SilhouetteJellyfish.cxx: example_silhouette_jellyfish.png).
file(GLOB vtkfx_example_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Examples/*.cxx")
foreach(source IN LISTS vtkfx_example_sources)
  get_filename_component(example "${source}" NAME_WE)
  vtkfx_snake_case(snake "${example}")
  file(STRINGS "${source}" molecules REGEX "pymol-data")
  if(molecules AND NOT vtkfx_have_molecules)
    continue()
  endif()
  vtkfx_example_test(example_${snake} ${example} --data ${d})
endforeach()
