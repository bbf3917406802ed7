# Sphere impostors (vtkFXSphereImpostorMapper): coverage, depth and lighting are checked against
# analytic spheres per pixel in Unit/TestSphereImpostorMapper.cxx; these pin the pictures. A
# random cloud intersecting itself, and a real molecule (pymol-data's peptide, element colours).
vtkfx_render_test(impostor_spheres --size ${s} --source spheres:count=400,seed=3,radius=0.08 --color 0.3,0.6,0.9 --specular 0.5 --specular-power 30 --camera-position 2,1.5,3.5 --focal-point 0,0,0)
if(vtkfx_have_molecules)
  vtkfx_render_test(impostor_pdb_peptide --size ${s} --input ${vtkfx_molecules}/pept.pdb --specular 0.4 --specular-power 30 --background 1,1,1)
endif()
