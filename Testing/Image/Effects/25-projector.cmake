# Projectors (vtkFXProjectorPass, book chapter 25): checked against CPU models in
# Unit/TestProjectorPass.cxx (at the viewing camera the image itself; on a sphere the texel where
# the hit faces the projector inside its frustum, nothing elsewhere); these pin the pictures. The
# planet's map projected from the front left onto a ball on a floor (added as light: the ball's
# side away from the projector and the floor in its shadow's place both take it, since the pass
# keeps no depth from the projector), then onto the CAD part as a slide (multiplying its colour).
vtkfx_render_test(projector_add --size ${s} --source plane:size=6,resolution=16 --color 0.3,0.3,0.3 --source sphere:radius=0.8,center=0.4,0.3,0.8,resolution=64 --color 0.5,0.5,0.5 --camera-position 0,-6,5 --focal-point 0,0,0.3 --view-up 0,0,1 --pass projector:image=${d}/planet_map.png,position=-2.5,-3,2.5,focal-point=0.3,0.3,0.6,view-up=0,0,1,view-angle=28)
vtkfx_render_test(projector_modulate --size ${s} --input ${d}/cad_part.vtp --color 0.9,0.9,0.9 --camera-position 3,-4,3 --focal-point 0,0,0.6 --view-up 0,0,1 --background 0.95,0.95,0.92 --pass projector:image=${d}/planet_map.png,position=2,-3,4,focal-point=0,0,0.6,view-up=0,0,1,view-angle=35,blend=modulate)
