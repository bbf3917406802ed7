# Fresnel highlights (vtkFXFresnelEffect): checked against the Fresnel
# equations in Unit/TestFresnelEffect.cxx; these pin the pictures. A torus
# lit from the front (its head-on highlight fades to F = 4 %) and from behind
# (the rims catch the light at grazing angles).
set(fresnel_scene --size ${s} --source torus:resolution=96 --color 0.15,0.25,0.45 --specular 1 --specular-power 10 --light directional:dir=0.3,1,-0.5,intensity=0.5 --light directional:dir=0,-1,-0.15,intensity=3 --camera-position 0,-6,1 --focal-point 0,0,0 --view-up 0,0,1 --background 0.02,0.02,0.04)
vtkfx_render_test(fresnel_schlick ${fresnel_scene} --effect fresnel)
vtkfx_render_test(fresnel_exact ${fresnel_scene} --effect fresnel:mode=exact,index=1.33)
vtkfx_render_test(fresnel_opacity ${fresnel_scene} --opacity 0.3 --effect fresnel:mode=exact,opacity=1 --pass oit:method=lists)
