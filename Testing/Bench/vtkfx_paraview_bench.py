# pvbatch vtkfx_paraview_bench.py OUT_PREFIX [RESOLUTION] [FRAMES]: the plugin's scale rows.
# A sphere of about 2 x RESOLUTION^2 triangles (default 1000: 2M), split across the ranks, drawn
# in two views of one window size: ParaView's plain Surface and the same surface with a vtkfx
# effect, or in the vtkfx Render View with its outlines or translucency; frames of the two views interleaved (plain, effect, plain, ...) so that the ratio
# comes from the same seconds. Writes OUT_PREFIX.json (median frame times, ranks, triangles)
# and OUT_PREFIX.<effect>.png (each effect's last frame, for the -np 2 against -np 1 difference).
import json
import statistics
import sys
import time

from paraview import servermanager
from paraview.simple import *

prefix = sys.argv[1]
resolution = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
frames = int(sys.argv[3]) if len(sys.argv) > 3 else 8
size = [640, 640]
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

# effect: (representation, properties, the plain surface's properties, the effect's view and
# its properties; the plain view is ParaView's RenderView)
cases = {
    "toon": ("vtkfx Toon", {"ToonBands": 3}, {}, "RenderView", {}),
    "silhouette": ("vtkfx Silhouette", {"Opacity": 0.5}, {"Opacity": 0.5}, "RenderView", {}),
    "cutaway": ("vtkfx Cutaway", {"CutawayPlane": "0,1,0,0.1", "CutawayBackColor": [0.9, 0.3, 0.2]},
                {}, "RenderView", {}),
    "outline (view)": ("Surface", {}, {}, "vtkfxRenderView", {"OutlineWidth": 2}),
    "lists (view, opacity 0.5)": ("Surface", {"Opacity": 0.5}, {"Opacity": 0.5}, "vtkfxRenderView",
                                  {"OrderIndependentMethod": "lists"}),
}
sphere = Sphere(ThetaResolution=resolution, PhiResolution=resolution, Radius=0.5)
sphere.UpdatePipeline()
triangles = sphere.GetDataInformation().GetNumberOfCells()


def make_view(representation, properties, view_type="RenderView", view_properties={}):
    view = CreateView(view_type)
    for name, value in view_properties.items():
        setattr(view, name, value)
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.CameraPosition = [1.2, 0.9, 2.6]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    display = Show(sphere, view)
    display.SetRepresentationType(representation)
    for name, value in properties.items():
        setattr(display, name, value)
    return view


results = {"ranks": ranks, "triangles": triangles, "size": size, "frames": frames, "rows": []}
for effect, (representation, properties, plain_properties, view_type, view_properties) in \
        cases.items():
    plain = make_view("Surface", plain_properties)
    fx = make_view(representation, properties, view_type, view_properties)
    for view in (plain, fx):  # first frames: data to the ranks, shaders compiled
        Render(view)
        Render(view)
    times = {"plain": [], "effect": []}
    for _ in range(frames):
        for name, view in (("plain", plain), ("effect", fx)):
            start = time.perf_counter()
            view.StillRender()
            times[name].append(time.perf_counter() - start)
    SaveScreenshot("%s.%s.png" % (prefix, effect.split()[0]), fx, ImageResolution=size)
    row = {"effect": effect, "plain_ms": 1e3 * statistics.median(times["plain"]),
           "effect_ms": 1e3 * statistics.median(times["effect"])}
    row["ratio"] = row["effect_ms"] / row["plain_ms"]
    results["rows"].append(row)
    print("%s: plain %.1f ms, effect %.1f ms, ratio %.2f (%d ranks, %d triangles)" % (
        effect, row["plain_ms"], row["effect_ms"], row["ratio"], ranks, triangles))
    Delete(plain)
    Delete(fx)
with open(prefix + ".json", "w") as f:
    json.dump(results, f, indent=1)
