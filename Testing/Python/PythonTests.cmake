# The Python package from Debian's /usr/bin/python3: the effects and passes
# against their models (headless and in VTK's X window), the import orders
# with and without vtkfx-python, the Python examples against the C++
# examples' baselines, and a vedo scene headless and on screen.
set(py /usr/bin/python3)
set(py_path "PYTHONPATH=${VTKFX_PYTHON_PACKAGE_DIR}:${CMAKE_CURRENT_LIST_DIR}:${PROJECT_SOURCE_DIR}/Examples/Python")
set(launcher "${CMAKE_BINARY_DIR}/bin/vtkfx-python")
# headless: no DISPLAY, whatever the caller has
set(headless ${CMAKE_COMMAND} -E env --unset=DISPLAY "${py_path}")
set(onscreen ${vtkfx_xvfb_run} ${CMAKE_COMMAND} -E env "${py_path}")

add_test(NAME python.effects_and_passes_match_their_models
  COMMAND ${headless} ${py} "${CMAKE_CURRENT_LIST_DIR}/test_effects.py")
add_test(NAME python.x.effects_and_passes_match_their_models
  COMMAND ${onscreen} VTKFX_TEST_WINDOW=x ${py} "${CMAKE_CURRENT_LIST_DIR}/test_effects.py")
add_test(NAME python.import_orders_and_the_launcher
  COMMAND ${onscreen} "VTKFX_PYTHON_LAUNCHER=${launcher}" ${py}
    "${CMAKE_CURRENT_LIST_DIR}/test_import_order.py")
string(REPLACE ";" "," backends "${VTKFX_HEADLESS_BACKENDS}")
add_test(NAME python.headless_backends_draw_alike
  COMMAND ${headless} "VTKFX_TEST_BACKENDS=${backends}" ${py}
    "${CMAKE_CURRENT_LIST_DIR}/test_headless_backends.py")
set_tests_properties(python.effects_and_passes_match_their_models
  python.headless_backends_draw_alike PROPERTIES LABELS "python")
set_tests_properties(python.x.effects_and_passes_match_their_models
  python.import_orders_and_the_launcher PROPERTIES LABELS "python;x" FIXTURES_REQUIRED xvfb)

# The Python examples draw the C++ examples' pictures: the same baselines.
set(examples "${PROJECT_SOURCE_DIR}/Examples/Python")
# Every Examples/Python/NAME.py with a C++ twin Examples/NAME.cxx.
file(GLOB scripts CONFIGURE_DEPENDS "${examples}/*.py")
foreach(path IN LISTS scripts)
  get_filename_component(script "${path}" NAME_WE)
  if(NOT EXISTS "${PROJECT_SOURCE_DIR}/Examples/${script}.cxx")
    continue() # vedo's example (below) and the support module
  endif()
  vtkfx_snake_case(baseline "${script}")
  set(baseline example_${baseline})
  set(x_thresholds)
  if(script STREQUAL "CadPartEdges")
    # measured: 70 pixels, all on the 2 px crease lines, up to 73 levels, RMS 2.26
    set(x_thresholds MAX_BAD_PIXELS 90 MAX_RMS 3 REASON "its 2 px wide lines rasterise differently in VTK's X window's GL context than in the headless ones (only line pixels differ)")
  endif()
  vtkfx_headless_image_test(python_${baseline} BASELINE "${vtkfx_baselines}/${baseline}.png"
    COMMAND ${headless} ${py} "${examples}/${script}.py" --data "${PROJECT_SOURCE_DIR}/Data")
  vtkfx_add_image_test(python.x.${baseline} BASELINE "${vtkfx_baselines}/${baseline}.png" ${x_thresholds}
    COMMAND ${onscreen} ${py} "${examples}/${script}.py" --data "${PROJECT_SOURCE_DIR}/Data" --window x)
  set_tests_properties(image.python_${baseline} PROPERTIES LABELS "image;python")
  if(VTKFX_USE_OSMESA)
    set_tests_properties(image.egl.python_${baseline} PROPERTIES LABELS "image;python;egl")
  endif()
  set_tests_properties(image.python.x.${baseline} PROPERTIES LABELS "image;python;x"
    FIXTURES_REQUIRED xvfb)
endforeach()

# vedo (Debian python3-vedo): headless through vtkfx-python (vedo imports VTK
# before the script can import vtkfx), and in VTK's X window.
vtkfx_headless_image_test(vedo_toon BASELINE_DIR "${vtkfx_baselines}"
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${launcher} "${examples}/VedoToon.py"
    --data "${PROJECT_SOURCE_DIR}/Data")
vtkfx_add_image_test(x.vedo_toon BASELINE "${vtkfx_baselines}/vedo_toon.png"
  COMMAND ${onscreen} ${py} "${examples}/VedoToon.py" --data "${PROJECT_SOURCE_DIR}/Data" --window x)
set_tests_properties(image.vedo_toon PROPERTIES LABELS "image;python")
if(VTKFX_USE_OSMESA)
  set_tests_properties(image.egl.vedo_toon PROPERTIES LABELS "image;python;egl")
endif()
set_tests_properties(image.x.vedo_toon PROPERTIES LABELS "image;python;x" FIXTURES_REQUIRED xvfb)

# The notebook (Examples/Notebooks), executed by nbclient in Debian's python3 kernel (ipykernel),
# headless: each inline picture (vtkfx.display) against its baseline.
set(notebook "${PROJECT_SOURCE_DIR}/Examples/Notebooks/EffectsInANotebook.ipynb")
foreach(picture IN ITEMS 1 2)
  set(name notebook_effects_${picture})
  vtkfx_headless_image_test(${name} BASELINE_DIR "${vtkfx_baselines}"
    COMMAND ${headless} ${py} "${CMAKE_CURRENT_LIST_DIR}/run_notebook.py" "${notebook}"
      --image ${picture})
  set_tests_properties(image.${name} PROPERTIES LABELS "image;python;notebook")
  if(VTKFX_USE_OSMESA)
    set_tests_properties(image.egl.${name} PROPERTIES LABELS "image;python;notebook;egl")
  endif()
endforeach()
