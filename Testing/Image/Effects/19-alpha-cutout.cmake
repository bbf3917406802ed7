# Transparent textures (vtkFXAlphaCutoutEffect, book chapter 19): checked against a CPU model of
# the texture coordinates, the cut and the blend in Unit/TestAlphaCutoutEffect.cxx; these pin the
# pictures. The made-up planet with alpha 1 on land (Data/planet_land_alpha.png): the water cut
# away (the far side's land seen through it, from inside), and blended through the lists.
set(cutout_scene --size ${s} --source textured-sphere:resolution=64 --camera-position 1.2,-2.2,1.4 --focal-point 0,0,0 --view-up 0,0,1 --background 0.1,0.1,0.15)
vtkfx_render_test(alpha_cutout_water ${cutout_scene} --effect alpha-cutout:map=${d}/planet_land_alpha.png)
vtkfx_render_test(alpha_cutout_blended ${cutout_scene} --opacity 0.6 --effect alpha-cutout:map=${d}/planet_land_alpha.png,blend=1,threshold=0 --pass oit:method=lists)
