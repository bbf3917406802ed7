# Cookies (vtkFXCookieEffect, book chapter 23): checked against a CPU model of the light's frame,
# the projective lookup and VTK's Phong model in Unit/TestCookieEffect.cxx; these pin the
# pictures. A sphere on a floor under a spot light through a window (Data/cookie_window.png:
# the map spans the cone, the sphere's shadow-free side takes the panes too), then a directional
# light's cookie repeating across the scene with a dim fill light beside it.
set(cookie_scene --size ${s} --source plane:size=6,resolution=96 --color 0.85,0.85,0.8 --source sphere:radius=0.8,center=0.4,0.3,0.8,resolution=64 --color 0.9,0.6,0.4 --specular 0.4 --specular-power 30 --camera-position 0,-6,5 --focal-point 0,0,0.3 --view-up 0,0,1)
vtkfx_render_test(cookie_spot ${cookie_scene} --light positional:pos=-1,-1,5,focal-point=0,0,0,cone-angle=24,exponent=0.5,cookie=${d}/cookie_window.png --light directional:dir=1,1,-1,intensity=0.15)
vtkfx_render_test(cookie_directional ${cookie_scene} --light directional:dir=0.4,0.5,-1,cookie=${d}/cookie_window.png,cookie-size=2.2,cookie-up=1,1,0 --light headlight:intensity=0.15)
