# vtkfx-render on bad input: exit status 2 and exactly one line naming the
# problem (Testing/Image/CheckCommand.cmake checks both).
set(vtkfx_check_command "${CMAKE_CURRENT_LIST_DIR}/CheckCommand.cmake")
function(vtkfx_command_test name rc regex)
  string(REPLACE ";" "^^" command "$<TARGET_FILE:vtkfx-render>;${ARGN}")
  add_test(NAME command.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}"
    "-DEXPECT_RC=${rc}" "-DEXPECT_REGEX=${regex}" -P "${vtkfx_check_command}")
  set_tests_properties(command.${name} PROPERTIES LABELS "command")
endfunction()

set(out "${vtkfx_test_output}/command.png")
# An STL with no triangles, and a file that is not what its extension says.
file(WRITE "${vtkfx_test_output}/empty.stl" "solid empty\nendsolid empty\n")
file(WRITE "${vtkfx_test_output}/garbage.vtp" "this is not XML\n")
file(WRITE "${vtkfx_test_output}/mesh.txt" "not a mesh format\n")

vtkfx_command_test(unknown_option 2 "^vtkfx-render: unknown option '--frobnicate'" --frobnicate)
vtkfx_command_test(missing_file 2 "^vtkfx-render: --input /nonexistent/mesh.vtp: no such file$" --input /nonexistent/mesh.vtp --output ${out})
vtkfx_command_test(unreadable_file 2 "^vtkfx-render: --input .*garbage.vtp: cannot be read \\(Error parsing XML" --input ${vtkfx_test_output}/garbage.vtp --output ${out})
vtkfx_command_test(empty_mesh 2 "^vtkfx-render: --input .*empty.stl is an empty mesh" --input ${vtkfx_test_output}/empty.stl --output ${out})
vtkfx_command_test(unknown_type 2 "unknown file type '.txt' \\(valid: .vtp .vtu .vtk .stl .ply .obj .pdb\\)$" --input ${vtkfx_test_output}/mesh.txt --output ${out})
vtkfx_command_test(unknown_source 2 "unknown source 'sphre' \\(valid: cube, klein, mobius, plane, sphere, spheres, textured-sphere, torus\\)$" --source sphre --output ${out})
vtkfx_command_test(out_of_range 2 "^vtkfx-render: --opacity: 7 is out of range \\[0, 1\\]$" --source sphere --opacity 7 --output ${out})
vtkfx_command_test(unknown_effect 2 "^vtkfx-render: --effect: unknown effect 'glow'" --source sphere --effect glow --output ${out})
vtkfx_command_test(unknown_pass_parameter 2 "unknown parameter 'layers' \\(valid: peels, occlusion\\)$" --source sphere --pass depth-peeling:layers=2 --output ${out})
vtkfx_command_test(bad_output_type 2 "^vtkfx-render: cannot write .*command.bmpx" --source sphere --output ${vtkfx_test_output}/command.bmpx)
vtkfx_command_test(renders 0 "^$" --source sphere --output ${out} --output-float ${vtkfx_test_output}/command.exr)
vtkfx_command_test(list_effects 0 "^$" --list-effects)
vtkfx_command_test(cutaway_zero_normal 2 "^vtkfx-render: --effect cutaway:plane: the normal must not be 0,0,0$" --source sphere --effect cutaway:plane=0,0,0,1 --output ${out})
vtkfx_command_test(skylight_zero_up 2 "^vtkfx-render: --effect skylight:up: 0,0,0 is not a direction$" --source sphere --effect skylight:up=0,0,0 --output ${out})
vtkfx_command_test(fresnel_index_below_one 2 "^vtkfx-render: --effect fresnel:index: 0.5 is out of range \\[1, 100\\]$" --source sphere --effect fresnel:index=0.5 --output ${out})
vtkfx_command_test(translucent_surface_bad_colour 2 "^vtkfx-render: --effect translucent-surface:diffuse: " --source sphere --effect translucent-surface:diffuse=2,0,0 --output ${out})
vtkfx_command_test(brushed_metal_tcoords_without_tcoords 2 "^vtkfx-render: --effect brushed-metal: tangent=tcoords: the mesh has no point texture coordinates$" --source sphere --effect brushed-metal:tangent=tcoords --output ${out})
vtkfx_command_test(translucent_body_culled 2 "^vtkfx-render: --effect translucent-body: the body's thickness needs both faces, not back-face culling$" --source sphere --culling back --effect translucent-body --output ${out})
vtkfx_command_test(brushed_metal_zero_axis 2 "^vtkfx-render: --effect brushed-metal:axis: 0,0,0 is not a direction$" --source sphere --effect brushed-metal:axis=0,0,0 --output ${out})
vtkfx_command_test(impostors_take_no_effects 2 "^vtkfx-render: --effect toon: --source spheres draws sphere impostors, which take no per-actor effects but sphere-shadows yet$" --source spheres:count=10 --effect toon --output ${out})
vtkfx_command_test(spheres_count_zero 2 "^vtkfx-render: --source spheres:count: 0 is out of range" --source spheres:count=0 --output ${out})
vtkfx_command_test(cutaway_box_order 2 "^vtkfx-render: --effect cutaway:box: each minimum must not exceed its maximum$" --source sphere --effect cutaway:box=1,0,0,1,0,1 --output ${out})

# GL that cannot be set up headless: one report naming the cause and the fix,
# exit 1, no crash, earlier output kept (CheckGLFailure.cmake). VTK 9.1 to 9.3 only: from
# 9.4 glad calls GL through the window's loader, and no lookup order can go wrong
# (VTKFX_VTK_GLAD, Module/Effects/vtkfxOpenGL.h, with the same version).
if(VTK_VERSION VERSION_LESS "9.3.20240913")
  string(REPLACE ";" "^^" command "$<TARGET_FILE:vtkfx-render>;--source;sphere;--output;${vtkfx_test_output}/gl-failure.png")
  add_test(NAME command.headless_gl_lookup_order_reported COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${command}" "-DOUTPUT=${vtkfx_test_output}/gl-failure.png"
    -P "${CMAKE_CURRENT_LIST_DIR}/CheckGLFailure.cmake")
  set_tests_properties(command.headless_gl_lookup_order_reported PROPERTIES LABELS "command")
endif()

# Windows: --window x and --interactive need a display; without one, exit 2
# and one line. vtkfx-render hands them to vtkfx-render-x.
vtkfx_command_test(window_x_without_display 2 "^vtkfx-render: --window x and --interactive need an X display: DISPLAY is not set$" --window x --source sphere --output ${out})
vtkfx_command_test(interactive_without_display 2 "^vtkfx-render: --window x and --interactive need an X display: DISPLAY is not set$" --interactive --source sphere)
vtkfx_command_test(window_unknown 2 "^vtkfx-render: --window: 'glx' \\(valid: headless, egl, osmesa, x\\)$" --window glx --source sphere --output ${out})
set_tests_properties(command.window_x_without_display command.interactive_without_display
  PROPERTIES ENVIRONMENT "DISPLAY=")

# Headless backends (Documentation/headless-rendering.md): --verbose says which drew; auto
# takes EGL (Mesa's surfaceless platform here) and OSMesa where libEGL cannot be loaded; an
# explicit --window egl without libEGL is one report, exit 1, the earlier output kept.
set(gl_drawn "(Core Profile) Mesa [0-9][^ ]* / llvmpipe") # Debian 13: "Mesa 25.0.7-2+deb13u1"
string(REPLACE "(" "\\(" gl_drawn "${gl_drawn}")
string(REPLACE ")" "\\)" gl_drawn "${gl_drawn}")
vtkfx_command_test(window_egl_says_so 0 "^vtkfx-render: drew headless through EGL, (surfaceless|device [0-9]+|software device), EGL 1\\.[0-9]+: [0-9.]+ ${gl_drawn}" --window egl --verbose --source sphere --output ${out})
if(VTKFX_USE_OSMESA)
vtkfx_command_test(window_osmesa_says_so 0 "^vtkfx-render: drew headless through OSMesa: [0-9.]+ ${gl_drawn}" --window osmesa --verbose --source sphere --output ${out})
vtkfx_command_test(window_headless_is_egl_here 0 "^vtkfx-render: drew headless through EGL, " --verbose --source sphere --output ${out})
vtkfx_command_test(window_headless_without_egl_is_osmesa 0 "^vtkfx-render: drew headless through OSMesa \\(auto: EGL refused: /nonexistent/libEGL.so.1 cannot be loaded" --verbose --source sphere --output ${out})
vtkfx_command_test(window_environment_picks_osmesa 0 "^vtkfx-render: drew headless through OSMesa: " --verbose --source sphere --output ${out})
# (auto whatever the environment says: the sanitizer runs export VTKFX_HEADLESS=osmesa)
set_tests_properties(command.window_headless_without_egl_is_osmesa
  PROPERTIES ENVIRONMENT "VTKFX_EGL_LIBRARY=/nonexistent/libEGL.so.1;VTKFX_HEADLESS=auto")
set_tests_properties(command.window_environment_picks_osmesa PROPERTIES ENVIRONMENT "VTKFX_HEADLESS=osmesa")
endif()
string(REPLACE ";" "^^" command "$<TARGET_FILE:vtkfx-render>;--window;egl;--source;sphere;--output;${vtkfx_test_output}/egl-failure.png")
add_test(NAME command.window_egl_without_libegl_reported COMMAND ${CMAKE_COMMAND}
  "-DCOMMAND=${command}" "-DOUTPUT=${vtkfx_test_output}/egl-failure.png"
  "-DENVIRONMENT=VTKFX_EGL_LIBRARY=/nonexistent/libEGL.so.1"
  "-DREPORT=the headless backend egl cannot be used: /nonexistent/libEGL.so.1 cannot be loaded"
  "-DPARTS=apt-get install libegl1 libegl-mesa0"
  -P "${CMAKE_CURRENT_LIST_DIR}/CheckGLFailure.cmake")
set_tests_properties(command.window_egl_without_libegl_reported PROPERTIES LABELS "command;egl")
# (label egl: they draw through EGL whatever the environment says; the sanitizer run leaves them out)
set_tests_properties(command.window_egl_says_so PROPERTIES LABELS "command;egl")
if(VTKFX_USE_OSMESA)
  set_tests_properties(command.window_headless_is_egl_here PROPERTIES LABELS "command;egl"
    ENVIRONMENT "VTKFX_HEADLESS=auto")
endif()

# Outputs: every path is checked before anything is written, so a bad second
# output leaves the first as it was (CheckKeptOutput.cmake); float outputs
# need a float image type; device files are refused.
# vtkfx_kept_output_test(<name> <exit status> <regex> <output> <command>...): the
# command exits so with one line matching, and the earlier <output> stays as it was.
set(vtkfx_command_dir "${CMAKE_CURRENT_LIST_DIR}")
function(vtkfx_kept_output_test name rc regex output)
  string(REPLACE ";" "^^" command "${ARGN}")
  add_test(NAME command.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}"
    "-DOUTPUT=${output}" "-DEXPECT_RC=${rc}" "-DEXPECT_REGEX=${regex}"
    -P "${vtkfx_command_dir}/CheckKeptOutput.cmake")
  set_tests_properties(command.${name} PROPERTIES LABELS "command")
endfunction()
vtkfx_kept_output_test(bad_second_output_keeps_the_first 2
  "^vtkfx-render: --output-float /nonexistent/k.exr: no such folder /nonexistent$"
  ${vtkfx_test_output}/keep.png
  $<TARGET_FILE:vtkfx-render> --source sphere --output ${vtkfx_test_output}/keep.png
  --output-float /nonexistent/k.exr)
# A full disk, as a file-size limit of 8 KiB (with-file-size-limit.sh: writes
# fail with EFBIG as on a full file system; the PNG needs about 25 KiB): exit 1
# with the reason, the earlier file kept.
vtkfx_kept_output_test(full_disk_keeps_the_earlier_file 1
  "^vtkfx-render: cannot write .*full-disk.png: .*[Ww]rite error" ${vtkfx_test_output}/full-disk.png
  ${CMAKE_CURRENT_LIST_DIR}/with-file-size-limit.sh 8 $<TARGET_FILE:vtkfx-render> --source sphere
  --size 600,600 --output ${vtkfx_test_output}/full-disk.png)
vtkfx_command_test(float_output_not_float 2 "^vtkfx-render: --output-float .*x.png: not a float image type \\(valid: .exr .tif .tiff .pfm\\)$" --source sphere --output-float ${vtkfx_test_output}/x.png)
vtkfx_command_test(output_device_refused 2 "^vtkfx-render: --output /dev/null: not a regular file$" --source sphere --output /dev/null)

# The accuracy budget (Documentation/accuracy-budget.md): --tolerance picks the silhouette's
# method on a sphere of about two triangles a pixel, and --report says which, within it
# (CheckFrameReport.cmake reads the JSON); bad values exit 2 with one line.
function(vtkfx_frame_report_test name what mode tolerance)
  set(report "${vtkfx_test_output}/${name}.json")
  string(REPLACE ";" "^^" command "$<TARGET_FILE:vtkfx-render>;${ARGN};--report;${report}")
  add_test(NAME command.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}"
    "-DREPORT=${report}" "-DEXPECT_WHAT=${what}" "-DEXPECT_MODE=${mode}"
    "-DEXPECT_TOLERANCE=${tolerance}" -P "${vtkfx_command_dir}/CheckFrameReport.cmake")
  set_tests_properties(command.${name} PROPERTIES LABELS "command")
endfunction()
set(fine_sphere --source sphere:resolution=250 --size 400,400 --opacity 0.3 --lighting off)
vtkfx_frame_report_test(report_auto_takes_vertex_within_a_loose_tolerance silhouette vertex 0.2
  ${fine_sphere} --effect silhouette:mode=auto --tolerance 0.2 --output ${out})
vtkfx_frame_report_test(report_default_tolerance_interpolates_the_cosine silhouette
  "fragment, V.N per vertex" 0.00392156863 ${fine_sphere} --effect silhouette:mode=auto --output ${out})
vtkfx_frame_report_test(report_tolerance_zero_is_exact silhouette fragment 0
  ${fine_sphere} --effect silhouette:mode=auto --tolerance 0 --output ${out})
vtkfx_command_test(tolerance_out_of_range 2 "^vtkfx-render: --tolerance: '2' is not a colour difference in \\[0, 1\\]$" --source sphere --tolerance 2 --output ${out})
vtkfx_command_test(tolerance_not_a_number 2 "^vtkfx-render: --tolerance: 'nan' is not a colour difference" --source sphere --tolerance nan --output ${out})
vtkfx_command_test(report_not_json 2 "^vtkfx-render: --report .*r.txt: the report is JSON \\(give FILE.json\\)$" --source sphere --report ${vtkfx_test_output}/r.txt --output ${out})
vtkfx_kept_output_test(bad_report_keeps_the_picture 2
  "^vtkfx-render: --report /nonexistent/r.json: no such folder /nonexistent$"
  ${vtkfx_test_output}/keep-report.png
  $<TARGET_FILE:vtkfx-render> --source sphere --output ${vtkfx_test_output}/keep-report.png
  --report /nonexistent/r.json)

# Hostile meshes that crashed vtkfx-render with a signal (Unit/TestMeshValidation.cxx has the
# full set): exit 2 and one line.
file(WRITE "${vtkfx_test_output}/zero-index.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
file(WRITE "${vtkfx_test_output}/count255.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n255 0 1 2\n")
file(WRITE "${vtkfx_test_output}/huge-header.vtp" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"2147483647\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys></Piece></PolyData></VTKFile>\n")
vtkfx_command_test(hostile_obj_zero_index 2 "^vtkfx-render: --input .*zero-index.obj: line 4: index 0 in '0' \\(zero and relative" --input ${vtkfx_test_output}/zero-index.obj --output ${out})
vtkfx_command_test(hostile_ply_list_count 2 "^vtkfx-render: --input .*count255.ply: face 0 lists 255 values but its line holds 3$" --input ${vtkfx_test_output}/count255.ply --output ${out})
vtkfx_command_test(hostile_vtp_header 2 "^vtkfx-render: --input .*huge-header.vtp: NumberOfPoints=2147483647 needs more data than the file's [0-9]+ bytes can hold$" --input ${vtkfx_test_output}/huge-header.vtp --output ${out})
# Costs capped where they stop being interactive, with the limits the classes have.
vtkfx_command_test(toon_outline_width_capped 2 "^vtkfx-render: --effect toon:outline-width: 1e30 pixels, at most 256 \\(or outline-units=world\\)$" --source sphere --effect toon:outline-width=1e30 --output ${out})
vtkfx_command_test(cutaway_cutters_capped 2 "^vtkfx-render: --effect cutaway: 18 cutters, at most 16 \\(each costs every fragment\\)$" --source sphere --effect cutaway:plane=0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,sphere=0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1,0,0,0,1 --output ${out})
# Degenerate cameras and scales: refused with the reason, or corrected with a warning.
vtkfx_command_test(camera_at_the_focal_point 2 "^vtkfx-render: --camera-position 0,0,0 is the focal point \\(the scene's centre\\): the camera needs a direction to look in$" --source sphere --camera-position 0,0,0 --output ${out})
vtkfx_command_test(camera_far_away 2 "^vtkfx-render: --camera-position: 1e300 is out of range \\[-1e\\+15, 1e\\+15\\]$" --source sphere --camera-position 0,0,1e300 --output ${out})
vtkfx_command_test(tiny_sphere 2 "^vtkfx-render: --source sphere:radius: 1e-30 is out of range \\[1e-15, 1e\\+15\\]$" --source sphere:radius=1e-30 --output ${out})
vtkfx_command_test(spot_light_at_its_focal_point 2 "^vtkfx-render: --light positional: pos and focal-point are the same point, so the spot light \\(cone-angle 30\\) has no direction to aim in$" --source sphere --light positional:pos=0,0,2,focal-point=0,0,2,cone-angle=30 --output ${out})
vtkfx_command_test(view_up_along_the_view 0 "^vtkfx-render: warning: --view-up is parallel to the view direction; using 1,0,0 instead$" --source sphere --view-up 0,0,1 --output ${out})
vtkfx_command_test(planar_shadow_zero_normal 2 "^vtkfx-render: --pass planar-shadow:plane: the normal NX,NY,NZ must not be 0,0,0$" --source sphere --pass planar-shadow:plane=0,0,0,1 --output ${out})
vtkfx_command_test(planar_shadow_three_numbers 2 "^vtkfx-render: --pass planar-shadow:plane: expected four numbers NX,NY,NZ,D, got '0,0,1'$" --source sphere --pass planar-shadow:plane=0,0,1 --output ${out})
vtkfx_command_test(sphere_shadows_without_spheres 2 "^vtkfx-render: --effect sphere-shadows: no sphere impostors cast shadows \\(give --input FILE.pdb or --source spheres too\\)$" --source plane --effect sphere-shadows --output ${out})
vtkfx_command_test(light_radii_differ 2 "^vtkfx-render: --light radius: the lights give different radii \\(0.1, 0.2\\); --effect sphere-shadows takes one for all lights$" --source spheres:count=10 --light directional:dir=0,0,-1,radius=0.1 --light positional:pos=0,0,3,radius=0.2 --output ${out})
vtkfx_command_test(spherical_texture_missing_map 2 "^vtkfx-render: --effect spherical-texture:map: '/nonexistent/map.png': no such file$" --source sphere --effect spherical-texture:map=/nonexistent/map.png --output ${out})
vtkfx_command_test(spherical_texture_not_an_image 2 "^vtkfx-render: --effect spherical-texture:map: '.*garbage.vtp': " --source sphere --effect spherical-texture:map=${vtkfx_test_output}/garbage.vtp --output ${out})
vtkfx_command_test(spherical_texture_zero_pole 2 "^vtkfx-render: --effect spherical-texture:pole: 0,0,0 is not a direction$" --source sphere --effect spherical-texture:map=${PROJECT_SOURCE_DIR}/Data/planet_map.png,pole=0,0,0 --output ${out})
vtkfx_command_test(texture_missing 2 "^vtkfx-render: --texture: '/nonexistent/map.png': no such file$" --source textured-sphere --texture /nonexistent/map.png --output ${out})
vtkfx_command_test(glossy_texture_without_tcoords 2 "^vtkfx-render: --effect glossy-texture: the mesh has no point texture coordinates$" --source sphere --effect glossy-texture:map=${PROJECT_SOURCE_DIR}/Data/planet_land_alpha.png --output ${out})
vtkfx_command_test(glossy_texture_missing_map 2 "^vtkfx-render: --effect glossy-texture:map: '/nonexistent/map.png': no such file$" --source textured-sphere --effect glossy-texture:map=/nonexistent/map.png --output ${out})
vtkfx_command_test(projector_without_image 2 "^vtkfx-render: --pass projector needs image=FILE$" --source sphere --pass projector:position=0,0,3 --output ${out})
vtkfx_command_test(projector_at_its_focal_point 2 "^vtkfx-render: --pass projector: position and focal-point are the same point, so the projector has no direction$" --source sphere --pass projector:image=${PROJECT_SOURCE_DIR}/Data/planet_map.png,position=0,0,0 --output ${out})
vtkfx_command_test(projector_up_along_its_direction 2 "^vtkfx-render: --pass projector:view-up is along the projector's direction \\(or 0,0,0\\): the image has no up$" --source sphere --pass projector:image=${PROJECT_SOURCE_DIR}/Data/planet_map.png,position=0,0,3,view-up=0,0,1 --output ${out})
vtkfx_command_test(projector_missing_image 2 "^vtkfx-render: --pass projector:image: '/nonexistent/slide.png': no such file$" --source sphere --pass projector:image=/nonexistent/slide.png --output ${out})
vtkfx_command_test(cookie_on_a_point_light 2 "^vtkfx-render: --light positional:cookie needs a spot light \\(cone-angle below 90\\): a point light's cookie would be a cube map$" --source plane --light positional:pos=0,0,2,cookie=${PROJECT_SOURCE_DIR}/Data/cookie_window.png --output ${out})
vtkfx_command_test(cookie_missing_file 2 "^vtkfx-render: --light directional:cookie: '/nonexistent/cookie.png': no such file$" --source plane --light directional:dir=0,0,-1,cookie=/nonexistent/cookie.png --output ${out})
vtkfx_command_test(cookie_size_without_cookie 2 "^vtkfx-render: --light directional:cookie-size is the cookie's size: give cookie=FILE$" --source plane --light directional:dir=0,0,-1,cookie-size=2 --output ${out})
vtkfx_command_test(cookie_zero_up 2 "^vtkfx-render: --light directional:cookie-up must not be 0,0,0$" --source plane --light directional:dir=0,0,-1,cookie=${PROJECT_SOURCE_DIR}/Data/cookie_window.png,cookie-up=0,0,0 --output ${out})
vtkfx_command_test(attenuation_map_on_a_directional_light 2 "^vtkfx-render: --light directional: unknown parameter 'attenuation-map'" --source plane --light directional:dir=0,0,-1,attenuation-map=${PROJECT_SOURCE_DIR}/Data/attenuation_smooth.png --output ${out})
vtkfx_command_test(attenuation_map_and_attenuation 2 "^vtkfx-render: --light positional: attenuation-map and attenuation are two attenuations of one light: give one$" --source plane --light positional:pos=0,0,2,attenuation=1,0,1,attenuation-map=${PROJECT_SOURCE_DIR}/Data/attenuation_smooth.png --output ${out})
vtkfx_command_test(attenuation_range_zero 2 "^vtkfx-render: --light positional:attenuation-range: 0 is out of range" --source plane --light positional:pos=0,0,2,attenuation-map=${PROJECT_SOURCE_DIR}/Data/attenuation_smooth.png,attenuation-range=0 --output ${out})
vtkfx_command_test(light_textures_on_impostors 2 "^vtkfx-render: --light directional:cookie: the spheres drawn as impostors take no light textures yet$" --source spheres:count=10 --light directional:dir=0,0,-1,cookie=${PROJECT_SOURCE_DIR}/Data/cookie_window.png --output ${out})
vtkfx_command_test(texture_layers_without_tcoords 2 "^vtkfx-render: --effect texture-layers: the mesh has no point texture coordinates$" --source sphere --effect texture-layers:day=${PROJECT_SOURCE_DIR}/Data/planet_map.png,night=${PROJECT_SOURCE_DIR}/Data/planet_night.png --output ${out})
vtkfx_command_test(texture_layers_missing_night 2 "^vtkfx-render: --effect texture-layers:night: '/nonexistent/night.png': no such file$" --source textured-sphere --effect texture-layers:day=${PROJECT_SOURCE_DIR}/Data/planet_map.png,night=/nonexistent/night.png --output ${out})
vtkfx_command_test(texture_layers_negative_night_color 2 "^vtkfx-render: --effect texture-layers:night-color: -1 is out of range \\[0, 1\\]$" --source textured-sphere --effect texture-layers:day=${PROJECT_SOURCE_DIR}/Data/planet_map.png,night-color=-1,0,0 --output ${out})
vtkfx_command_test(normal_map_without_tcoords 2 "^vtkfx-render: --effect normal-map: the mesh has no point texture coordinates$" --source sphere --effect normal-map:map=${PROJECT_SOURCE_DIR}/Data/planet_normal.png --output ${out})
vtkfx_command_test(normal_map_missing_map 2 "^vtkfx-render: --effect normal-map:map: '/nonexistent/bumps.png': no such file$" --source textured-sphere --effect normal-map:map=/nonexistent/bumps.png --output ${out})
vtkfx_command_test(normal_map_negative_strength 2 "^vtkfx-render: --effect normal-map:strength: -1 is out of range \\[0, 100\\]$" --source textured-sphere --effect normal-map:map=${PROJECT_SOURCE_DIR}/Data/planet_normal.png,strength=-1 --output ${out})
vtkfx_command_test(parallax_without_tcoords 2 "^vtkfx-render: --effect parallax: the mesh has no point texture coordinates$" --source sphere --effect parallax:height=${PROJECT_SOURCE_DIR}/Data/cobbles_height.png --output ${out})
vtkfx_command_test(parallax_missing_height 2 "^vtkfx-render: --effect parallax:height: '/nonexistent/heights.png': no such file$" --source plane --effect parallax:height=/nonexistent/heights.png --output ${out})
vtkfx_command_test(parallax_zero_steps 2 "^vtkfx-render: --effect parallax:steps: 0 is out of range \\[1, 256\\]$" --source plane --effect parallax:height=${PROJECT_SOURCE_DIR}/Data/cobbles_height.png,steps=0 --output ${out})
vtkfx_command_test(alpha_cutout_threshold_above_one 2 "^vtkfx-render: --effect alpha-cutout:threshold: 1.5 is out of range \\[0, 1\\]$" --source textured-sphere --effect alpha-cutout:threshold=1.5 --output ${out})
