# Parallax mapping (vtkFXParallaxEffect, book chapter 22): each method checked against its own
# CPU model and against the true hit of the view ray in Unit/TestParallaxEffect.cxx; these pin
# the pictures. A cobbled plane (Data/cobbles_height.png, 16-bit) at a low angle, its colour the
# height (glossy-texture) and its normals Data/cobbles_normal.png: the book's one step, then
# relief mapping (the default), both moving the coordinates the two effects after them read.
set(cobbles_scene --size ${s} --source plane --ambient 0.08 --color 0.95,0.88,0.78 --light directional:dir=-0.8,-0.9,-0.7 --camera-position 0,-0.7,0.55 --focal-point 0,0,0 --view-up 0,0,1 --view-angle 20 --background 0.01,0.01,0.03)
set(cobbles_readers --effect glossy-texture:map=${d}/cobbles_height.png --effect normal-map:map=${d}/cobbles_normal.png,frame=derivatives)
vtkfx_render_test(parallax_book ${cobbles_scene} --effect parallax:height=${d}/cobbles_height.png,scale=0.06,method=book,max-offset=0.03 ${cobbles_readers})
vtkfx_render_test(parallax_relief ${cobbles_scene} --effect parallax:height=${d}/cobbles_height.png,scale=0.06 ${cobbles_readers})
