# pvpython vtkfx_paraview_scene.py OUT.vtp [PIECE0.vtp [BODY.vtp [ATOMS.pdb]]]: the plugin tests'
# geometry, an open
# sphere (a 300-degree wedge, so that its inside shows) written in two pieces. One rank reads
# both, each of two ranks reads one: the same triangles with the same normals either way (a
# sphere source asked for pieces triangulates its seams otherwise, and thresholds such as toon's
# bands show the difference). PIECE0.vtp: the first piece alone (theta 0 to 150 degrees), what
# rank 0 of two draws, for the outline seam test. BODY.vtp: the whole sphere, closed, for the
# translucent body. ATOMS.pdb: 16 atoms (carbon and oxygen) on a ring of radius 5, 3 units
# above the plane z = 0, for the sphere impostors and their shadows (ParaView's PDB reader and
# vtkfx-render's read the same file).
import sys

from paraview.vtk.vtkFiltersSources import vtkSphereSource
from paraview.vtk.vtkIOXML import vtkXMLPolyDataWriter

sphere = vtkSphereSource()
sphere.SetRadius(0.5)
sphere.SetThetaResolution(48)
sphere.SetPhiResolution(48)
sphere.SetStartTheta(0)
sphere.SetEndTheta(300)
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(sphere.GetOutputPort()) # the source makes the two pieces
writer.SetNumberOfPieces(2)
writer.SetFileName(sys.argv[1] + ".tmp.vtp")
if not writer.Write():
    sys.exit("vtkfx_paraview_scene: cannot write " + sys.argv[1])
import os

os.replace(sys.argv[1] + ".tmp.vtp", sys.argv[1])
if len(sys.argv) > 2:
    sphere.UpdatePiece(0, 2, 0)  # the request the two-piece writer makes for its first piece
    writer.SetInputData(sphere.GetOutput())
    writer.SetNumberOfPieces(1)
    writer.SetFileName(sys.argv[2] + ".tmp.vtp")
    if not writer.Write():
        sys.exit("vtkfx_paraview_scene: cannot write " + sys.argv[2])
    os.replace(sys.argv[2] + ".tmp.vtp", sys.argv[2])
if len(sys.argv) > 3:
    sphere.SetEndTheta(360)  # closed: the thickness of a body needs its whole surface
    sphere.UpdatePiece(0, 1, 0)
    writer.SetInputData(sphere.GetOutput())
    writer.SetFileName(sys.argv[3] + ".tmp.vtp")
    if not writer.Write():
        sys.exit("vtkfx_paraview_scene: cannot write " + sys.argv[3])
    os.replace(sys.argv[3] + ".tmp.vtp", sys.argv[3])
if len(sys.argv) > 4:
    import math

    with open(sys.argv[4] + ".tmp", "w") as pdb:
        for i in range(16):
            a = 2 * math.pi * i / 16
            element = "O" if i % 4 == 0 else "C"
            # PDB's fixed columns: serial, name, residue, chain, number, x y z, occupancy, B,
            # element
            pdb.write("ATOM  %5d  %-3s ALA A%4d    %8.3f%8.3f%8.3f  1.00  0.00          %2s\n" % (
                i + 1, element, 1 + i // 4, 5 * math.cos(a), 5 * math.sin(a),
                3 + 0.5 * math.sin(3 * a), element))
        pdb.write("END\n")
    os.replace(sys.argv[4] + ".tmp", sys.argv[4])
