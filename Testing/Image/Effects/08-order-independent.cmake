# Order-independent translucency (vtkFXOrderIndependentPass.h and each method's pass), one test a method,
# on the nested isosurfaces with an opaque sphere inside.
set(oit_scene --size ${s} --input ${d}/nested_isosurfaces.vtp --color 0.3,0.6,1 --opacity 0.3 --source sphere:radius=0.1,center=0.3,0.15,0.05 --color 1,0.8,0.2 --background 0.1,0.1,0.12)
foreach(method additive multiplicative book peeling)
  vtkfx_render_test(oit_${method} ${oit_scene} --pass oit:method=${method})
endforeach()
foreach(weight 0 7 8 9 10)
  vtkfx_render_test(oit_weighted_w${weight} ${oit_scene} --pass oit:method=weighted,weight=${weight})
endforeach()
vtkfx_render_test(oit_lists ${oit_scene} --pass oit:method=lists)
# "exact" is the former name of "lists": the same picture.
vtkfx_add_image_test(oit_exact_is_lists BASELINE "${vtkfx_baselines}/oit_lists.png"
  COMMAND "$<TARGET_FILE:vtkfx-render>" ${oit_scene} --pass oit:method=exact)
# "auto" draws its first frame with the lists (nothing measured yet; they are exact), and a
# one-frame render is that frame: the same picture. Its later frames: TestOrderIndependentPass.
vtkfx_add_image_test(oit_auto_first_frame_is_lists BASELINE "${vtkfx_baselines}/oit_lists.png"
  COMMAND "$<TARGET_FILE:vtkfx-render>" ${oit_scene} --pass oit:method=auto)
