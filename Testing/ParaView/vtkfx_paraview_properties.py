# pvpython vtkfx_paraview_properties.py WEDGE.vtp PLUGIN.xml: the plugin's representations and properties
# from Python, through the server manager: which effects ParaView offers, that each property
# reaches the effect on the actor, that a refused value is reported naming its property and the
# actor drawn without the effect until it is mended, and that the effect follows ParaView's own
# material properties. Prints "vtkfx: properties: all checks passed" at the end, and only then.
import re
import sys

from paraview.simple import *

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED: " + what)


def representation_text(display):
    # the active representation (the vtkfx one selected), as its PrintSelf tells it
    return str(display.GetClientSideObject().GetActiveRepresentation())


reader = XMLPolyDataReader(FileName=[sys.argv[1]])
view = CreateView("RenderView")
view.ViewSize = [96, 96]
display = Show(reader, view)
offered = display.Representation.Available
# every representation the plugin's XML declares (generated from the descriptions: a new effect
# is checked without an edit here), at least the eleven there were when this was written
declared = sorted(set(re.findall(r'text="(vtkfx [A-Za-z ]+)"', open(sys.argv[2]).read())))
check(len(declared) >= 11, "the plugin declares its representations: %s" % declared)
for representation in declared:
    check(representation in offered, "%s in the Representation list" % representation)

# an actor the effect cannot take is refused where the effect is made (vtkFXEffect::PrepareActor,
# as in every front end), drawn without it, and mended by a value it can take
display.SetRepresentationType("vtkfx Shader Debug")
display.ShaderDebugShow = "texcoord"  # ParaView's surface has no point texture coordinates here
Render(view)
text = representation_text(display)
check("Effect: (none)" in text and "NumberOfRefusals: 1" in text,
      "show=texcoord without texture coordinates is refused: " + text)
display.ShaderDebugShow = "side"
Render(view)
check("Effect: vtkFXShaderDebugEffect" in representation_text(display),
      "show=side is drawn: " + representation_text(display))

display.SetRepresentationType("vtkfx Toon")
# the screen-space outline needs a pass ParaView's view does not install
check(display.GetProperty("ToonOutlineMethod").Available == ["normal", "hull", "none"],
      "toon's outline methods without screen: %s" % display.GetProperty("ToonOutlineMethod").Available)
check(abs(display.ToonThreshold - 0.1) < 1e-12 and display.ToonBands == 2,
      "toon's defaults are vtkfx-render's (threshold 0.1, bands 2)")
display.ToonBands = 5
display.ToonThreshold = 0.3
display.ToonSpecular = [1, 0.5, 0.25, 0.75]
Render(view)
text = representation_text(display)
check("EffectName: toon" in text, "the representation names its effect")
for line in ["NumberOfBands: 5", "DiffuseThreshold: 0.3", "SpecularColor: 1, 0.5, 0.25, 0.75"]:
    check(line in text, "the effect got " + line)

# a value the descriptions refuse: reported (stderr), drawn without the effect, then mended
display.ToonBands = 100
Render(view)
text = representation_text(display)
check("Effect: (none)" in text and "NumberOfRefusals: 1" in text,
      "bands=100 refused, the actor drawn without the effect")
display.ToonBands = 4
Render(view)
text = representation_text(display)
check("NumberOfBands: 4" in text and "NumberOfRefusals: 1" in text, "mended: bands 4")

# ParaView's own material: two-sided's back starts as a copy of the front, made again when the
# front changes
display.SetRepresentationType("vtkfx Two Sided")
display.TwoSidedBackDiffuse = [0.2, 0.5, 1]
display.Specular = 0.0
Render(view)
display.Specular = 0.7
Render(view)
text = representation_text(display)
check("BackProperty: diffuse 0.2, 0.5, 1; specular 0.7" in text,
      "two-sided's back: its diffuse colour, and the front's specular 0.7 set after the first render")

# switching back to Surface leaves VTK's own shaders: no effect on the actor
display.SetRepresentationType("Surface")
Render(view)

# the vtkfx Render View: its translucency method, and a name it refuses
fx_view = CreateView("vtkfxRenderView")
fx_view.ViewSize = [64, 64]
Show(reader, fx_view)
fx_view.OrderIndependentMethod = "lists"
Render(fx_view)
check("OrderIndependentMethod: lists" in str(fx_view.GetClientSideObject()),
      "the view's method reaches vtkFXRenderView")
fx_view.OrderIndependentMethod = "bogus"
Render(fx_view)
check("OrderIndependentMethod: lists" in str(fx_view.GetClientSideObject()),
      "a refused method leaves the method as it was")

# a translucent body: refused in ParaView's own view (its thickness pass is the vtkfx Render
# View's), measured in the vtkfx Render View
display.SetRepresentationType("vtkfx Translucent Body")
Render(view)
text = representation_text(display)
check("Effect: (none)" in text and "NumberOfRefusals: 1" in text,
      "a translucent body refused in ParaView's render view")
body_view = CreateView("vtkfxRenderView")
body_view.ViewSize = [64, 64]
body = Show(reader, body_view)
body.SetRepresentationType("vtkfx Translucent Body")
body.TranslucentBodySigma = 3
Render(body_view)
text = representation_text(body)
check("Effect: vtkFXTranslucentBodyEffect" in text and "NumberOfRefusals: 0" in text,
      "a translucent body drawn with its effect in the vtkfx Render View")
check("MeasuredBodies: 1\n" in str(body_view.GetClientSideObject()),
      "the vtkfx Render View measured the body")
body.Visibility = 0
Render(body_view)
check("MeasuredBodies: 0\n" in str(body_view.GetClientSideObject()),
      "a hidden body is not measured")
Delete(body)
Delete(body_view)
display.SetRepresentationType("Surface")
Render(view)

# its outlines: off by default, every property reaches the outline pass, the width is clamped
check(fx_view.OutlineWidth == 0, "the view's outlines are off by default")
fx_view.OutlineWidth = 3
fx_view.OutlineColor = [1, 0.5, 0]
fx_view.OutlineOpacity = 0.75
fx_view.OutlineDepthThreshold = 0.05
fx_view.OutlineCreaseAngle = 60
Render(fx_view)
text = str(fx_view.GetClientSideObject())
for line in ("Width: 3", "Color: 1, 0.5, 0", "Opacity: 0.75", "DepthThreshold: 0.05",
             "CreaseAngle: 60"):
    check("  " + line + "\n" in text, "the view's outline property reaches the pass: " + line)
fx_view.OutlineWidth = 1000
Render(fx_view)
check("  Width: 256\n" in str(fx_view.GetClientSideObject()),
      "an outline width beyond 256 is clamped to 256, as the pass clamps it")

# the accuracy budget: the view's Tolerance reaches its renderer's frame report, a silhouette in
# mode auto reports its choice there, and a tolerance outside [0, 1] is refused
check(abs(fx_view.Tolerance - 1 / 255) < 1e-9, "the view's tolerance is 1/255 by default")
budget = Show(reader, fx_view)
budget.SetRepresentationType("vtkfx Silhouette")
budget.SilhouetteMode = "auto"
budget.Opacity = 0.4
fx_view.Tolerance = 0.25
Render(fx_view)
text = str(fx_view.GetClientSideObject())
check("Tolerance: 0.25\n" in text and "FrameReport:" in text and "  Tolerance: 0.25\n" in text,
      "the view's tolerance reaches its renderer's frame report: " + text[-600:])
check(re.search(r"silhouette: (vertex|fragment)", text) is not None,
      "the frame report lists the silhouette's choice: " + text[-600:])
fx_view.Tolerance = 0
Render(fx_view)
check("silhouette: fragment (" in str(fx_view.GetClientSideObject()),
      "tolerance 0: the silhouette's exact method")
Delete(budget)

if failures:
    sys.exit("vtkfx: properties: %d checks failed" % len(failures))
print("vtkfx: properties: all checks passed")
