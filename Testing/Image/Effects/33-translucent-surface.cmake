# Translucent surfaces (vtkFXTranslucentSurfaceEffect): checked against a CPU
# model in Unit/TestTranslucentSurfaceEffect.cxx; these pin the pictures. A
# Moebius strip, one-sided, so one light is in front of some of it and behind
# the rest.
set(ts_shell --size ${s} --source mobius:resolution=128 --color 0.3,0.6,0.2 --ambient 0.2 --camera-position 1,-5.6,-2.6 --focal-point 0,0,0 --view-up 0,0,1 --light directional:dir=-1,2,-3 --background 0.05,0.05,0.08)
vtkfx_render_test(translucent_surface ${ts_shell} --effect translucent-surface:diffuse=0.4,0.8,0.2,forward=1,0.9,0.5,sharpness=8)
vtkfx_render_test(translucent_surface_two_sided ${ts_shell} --effect two-sided:back-diffuse=0.9,0.7,0.2 --effect translucent-surface:diffuse=0.4,0.8,0.2,forward=0,0,0)
