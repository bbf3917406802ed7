# Shader debugging (vtkFXShaderDebugEffect): each quantity is checked against what it is (the
# world normal, the position over the bounds, the direction to the eye, the texture coordinates,
# the depth, the side) at every covered pixel in Unit/TestShaderDebugEffect.cxx; these pin the
# pictures: the normals of a torus, the two sides of the one-sided Moebius strip, the texture
# coordinates of a plane seen at an angle.
vtkfx_render_test(shader_debug_normal_torus --size ${s} --source torus:resolution=64 --camera-position 0,-6.5,5 --focal-point 0,0,0 --view-up 0,0,1 --effect shader-debug)
vtkfx_render_test(shader_debug_side_mobius --size ${s} --source mobius:resolution=128 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --effect shader-debug:show=side)
vtkfx_render_test(shader_debug_texcoord_plane --size ${s} --source plane:size=2,resolution=8 --camera-position 1,-3,3 --focal-point 0,0,0 --view-up 0,0,1 --effect shader-debug:show=texcoord)
