# Soft shadows of spheres (vtkFXSphereShadowEffect): every receiver pixel is checked against the
# book's model over all spheres, and the model against a Monte-Carlo penumbra, in
# Unit/TestSphereShadowEffect.cxx; these pin the pictures: a random cloud over a floor under a
# sun of radius 0.04 rad, the peptide's atoms shadowing each other under a point light.
vtkfx_render_test(sphere_shadows_cloud --size ${s} --source plane:size=4,center=0,0,-0.8 --color 0.9,0.9,0.9 --effect sphere-shadows --source spheres:count=300,seed=2,radius=0.08,size=1.2 --color 0.3,0.6,0.9 --light directional:dir=-0.3,-0.2,-1,radius=0.04 --camera-position 0,-5,3 --focal-point 0,0,-0.3 --view-up 0,0,1)
if(vtkfx_have_molecules)
  vtkfx_render_test(sphere_shadows_peptide --size ${s} --input ${vtkfx_molecules}/pept.pdb --ambient 0.25 --specular 0.3 --specular-power 30 --effect sphere-shadows --light positional:pos=10,10,30,radius=2 --background 1,1,1)
endif()
