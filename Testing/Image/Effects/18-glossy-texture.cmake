# Glossy textures (vtkFXGlossyTextureEffect, book chapter 18): checked against a CPU model of the
# interpolated texture coordinates and GL's bilinear lookup in Unit/TestGlossyTextureEffect.cxx;
# these pin the pictures. The made-up planet with alpha 1 on land (Data/planet_land_alpha.png):
# the water glossy (the book's Earth), then the land (a gloss map read as it comes).
set(gloss_scene --size ${s} --source textured-sphere:resolution=64 --ambient 0.05 --specular 0.8 --specular-power 30 --light directional:dir=-1,0.2,-0.35 --camera-position 1.2,-2.2,1.0 --focal-point 0,0,0 --view-up 0,0,1 --background 0.01,0.01,0.03)
vtkfx_render_test(glossy_texture_water ${gloss_scene} --effect glossy-texture:map=${d}/planet_land_alpha.png,gloss=one-minus-alpha)
vtkfx_render_test(glossy_texture_land ${gloss_scene} --effect glossy-texture:map=${d}/planet_land_alpha.png,filter=linear)
