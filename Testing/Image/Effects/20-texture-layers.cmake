# Layers of textures (vtkFXTextureLayersEffect, book chapter 20): checked against a CPU model of
# the interpolated texture coordinates, GL's bilinear lookup and the key light's level in
# Unit/TestTextureLayersEffect.cxx; these pin the pictures. The made-up planet's day map and its
# towns' lights (Data/planet_night.png) under a sun from the side: the level per pixel, then the
# book's per-vertex level on a coarse sphere (the terminator follows its triangles).
set(layers_scene --size ${s} --light directional:dir=-1,-0.1,-0.2 --camera-position 0.6,-2.4,0.7 --focal-point 0,0,0 --view-up 0,0,1 --background 0.01,0.01,0.03)
vtkfx_render_test(texture_layers_pixel --source textured-sphere:resolution=64 ${layers_scene} --effect texture-layers:day=${d}/planet_map.png,night=${d}/planet_night.png)
vtkfx_render_test(texture_layers_vertex --source textured-sphere:resolution=12 ${layers_scene} --effect texture-layers:day=${d}/planet_map.png,night=${d}/planet_night.png,level=vertex,filter=linear)
