# /usr/bin/python3 vtkfx_paraview_seams.py ONE_RANK.png TWO_RANKS.png RANK0_ALONE.png
#
# Looks for outline seams where the ranks' pieces meet. The three pictures are
# vtkfx_paraview_outline.py's red outlines: of the whole wedge on one rank, of the whole wedge
# on two ranks composited by IceT, and of the first piece alone on one rank (rank 0's share).
# The two-rank picture must have exactly the one-rank picture's outline pixels: none where the
# pieces meet, none missing. The piece alone must have outline pixels the whole has not (its
# edges at the cut), so that the scene does put the ranks' boundary in the picture. Measured
# with the outline pass run on each rank before compositing (a probe, not kept): 647 outline
# pixels on two ranks that one rank has not, a line down the wedge where the pieces meet.
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

MIN_PIECE_EDGE_PIXELS = 200  # fewer: the cut is out of the picture, the test proves nothing
# a few antialiased edge pixels near the colour test may flip with the ranks' 1-level differences
MAX_SEAM_PIXELS = 5  # outlined on two ranks, not on one
MAX_LOST_PIXELS = 5  # outlined on one rank, not on two


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        sys.exit("vtkfx_paraview_seams: cannot read " + path)
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(int)
    return pixels[:, :3]


def outlined(rgb):
    # red outline (1, 0, 0) over grey or the dark background: red well above green and blue
    return (rgb[:, 0] > 120) & (rgb[:, 0] - numpy.maximum(rgb[:, 1], rgb[:, 2]) > 60)


if len(sys.argv) != 4:
    sys.exit("usage: vtkfx_paraview_seams.py ONE_RANK.png TWO_RANKS.png RANK0_ALONE.png")
one, two, alone = (outlined(read(p)) for p in sys.argv[1:])
piece_edges = int((alone & ~one).sum())
seam = int((two & ~one).sum())
lost = int((one & ~two).sum())
print("outline pixels: one rank %d, two ranks %d, rank 0's piece alone %d" %
      (int(one.sum()), int(two.sum()), int(alone.sum())))
print("outlined in rank 0's piece alone, not in the whole: %d (at least %d)" %
      (piece_edges, MIN_PIECE_EDGE_PIXELS))
print("seam: outlined on two ranks, not on one: %d (at most %d)" % (seam, MAX_SEAM_PIXELS))
print("lost: outlined on one rank, not on two: %d (at most %d)" % (lost, MAX_LOST_PIXELS))
if piece_edges < MIN_PIECE_EDGE_PIXELS or seam > MAX_SEAM_PIXELS or lost > MAX_LOST_PIXELS:
    sys.exit("vtkfx_paraview_seams: FAILED")
print("vtkfx_paraview_seams: no seams")
