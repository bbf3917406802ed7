"""The one-line switches: vtkfx-render's effects and passes from Python.

Keyword arguments are vtkfx-render's parameters with ``_`` for ``-``; values
are numbers, booleans (flags), strings (choices) or sequences (colours,
lists). They are checked by vtkfx-render's own command layer (the same
descriptions, the same messages, raised as ValueError) and the effects are
made by the same factories.
"""
import numbers

from . import _command, _loading


def _value(key, value):
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, numbers.Number):
        return repr(float(value)) if isinstance(value, float) else str(value)
    if isinstance(value, str):
        return value
    try:
        flat = []
        for item in value:
            if isinstance(item, (list, tuple)):
                flat.extend(item)  # ramp=[(r, g, b), ...]
            else:
                flat.append(item)
        return ",".join(_value(key, v) for v in flat)
    except TypeError:
        raise ValueError("%s: cannot use %r as a value" % (key, value)) from None


def _spec(name, params):
    if not isinstance(name, str) or not name:
        raise ValueError("the effect or pass name must be a non-empty string, got %r" % (name,))
    parts = []
    for key, value in params.items():
        cli = key.replace("_", "-")
        parts.append(cli + "=" + _value(cli, value))
    return name + (":" + ",".join(parts) if parts else "")


def _vtk_actor(actor):
    # vedo 2023.5 and later (Debian 13's 2025.5) hold the vtkActor in Mesh.actor; up to 2023.4
    # (Debian 12's) a Mesh is itself one
    inner = getattr(actor, "actor", None)
    return inner if inner is not None else actor


def add_effect(actor, name, **params):
    """Adds the effect ``name`` (%s) to the actor's
    effect stack, after any it has; returns the effect. A vedo Mesh works as it is (vedo 2023.4's
    is a vtkActor, later ones hold it in ``.actor``).
    translucent-body makes the actor translucent and needs set_pass on its renderer (any
    pass: the chain measures the bodies). An image parameter (spherical-texture's ``map``) takes
    a file name, a vtkImageData or a vtkTexture (its input image)."""
    images = {}
    for key, value in list(params.items()):
        if hasattr(value, "IsA") and (value.IsA("vtkImageData") or value.IsA("vtkTexture")):
            images[key] = value if value.IsA("vtkImageData") else value.GetInput()
            del params[key]
    effect = _command.add_effect(_vtk_actor(actor), _spec(name, params))
    for key, image in images.items():
        if image is None or not effect.SetImageParameter(key.replace("_", "-"), image):
            import vtkfx

            vtkfx.vtkFXEffectStack.For(_vtk_actor(actor)).RemoveEffect(effect)  # as before the call
            raise ValueError("--effect %s:%s: %s" % (name, key, "the vtkTexture has no input image"
                                                     if image is None else "takes no image"))
    return effect


def set_pass(renderer, name, **params):
    """Installs vtkfx-render's pass chain with one pass (%s) on the renderer; returns the
    renderer's new pass."""
    return _command.set_passes(renderer, [_spec(name, params)])


def set_passes(renderer, passes):
    """Several passes at once: ``[("oit", {"method": "lists"}), ("outline", {})]``."""
    return _command.set_passes(renderer, [_spec(name, dict(params)) for name, params in passes])


# The names in the docstrings come from the descriptions (vtkfxDescriptions.h).
add_effect.__doc__ %= ", ".join(_command.effect_names())
set_pass.__doc__ %= ", ".join(_command.pass_names())


def effect_names():
    """The effects' names, as add_effect and vtkfx-render --effect take them."""
    return _command.effect_names()


def pass_names():
    """The passes' names, as set_pass and vtkfx-render --pass take them."""
    return _command.pass_names()


def effects(actor, enabled_only=False):
    """The actor's effects, in composition order."""
    import vtkfx

    stack = vtkfx.vtkFXEffectStack.Find(_vtk_actor(actor))
    if stack is None:
        return []
    found = [stack.GetEffect(i) for i in range(stack.GetNumberOfEffects())]
    return [e for e in found if e.GetEnabled()] if enabled_only else found


def _renderer_of(view):
    # a vtkRenderer, or a vedo Plotter's (.renderer)
    inner = getattr(view, "renderer", None)
    return inner if inner is not None else view


def set_tolerance(renderer, tolerance=1.0 / 255.0):
    """The accuracy budget of the renderer's effects and passes, in colour units in [0, 1]
    (default 1/255): every mode=auto takes its cheapest method whose bound on the error is
    within it, from the next frame on; 0 takes every exact method. Returns the renderer's
    vtkFXFrameReport. ValueError outside [0, 1]."""
    import vtkfx

    try:
        value = float(tolerance)
    except (TypeError, ValueError):
        raise ValueError("tolerance: %r is not a number" % (tolerance,)) from None
    if not 0.0 <= value <= 1.0:  # NaN too
        raise ValueError("tolerance: %r is not a colour difference in [0, 1]" % (tolerance,))
    report = vtkfx.vtkFXFrameReport.For(_renderer_of(renderer))
    report.SetTolerance(value)
    return report


def frame_report(renderer):
    """What the renderer's last frame chose to meet its accuracy budget: a list of dicts, one
    for each actor's effect and each pass that chose, with "subject" (the vtkActor or pass),
    "what", "mode", "reason", "bound" (on the colour error against the exact method; inf where
    unknown), "tolerance" and "within". The vtkFXFrameReport itself:
    vtkfx.vtkFXFrameReport.For(renderer)."""
    import vtkfx

    report = vtkfx.vtkFXFrameReport.Find(_renderer_of(renderer))
    if report is None:
        return []
    return [
        {
            "subject": report.GetSubjectObject(i),
            "what": report.GetWhat(i),
            "mode": report.GetMode(i),
            "reason": report.GetReason(i),
            "bound": report.GetErrorBound(i),
            "tolerance": report.GetToleranceUsed(i),
            "within": bool(report.GetWithinTolerance(i)),
        }
        for i in range(report.GetNumberOfEntries())
    ]


def list_effects():
    """vtkfx-render --list-effects: every effect and pass with its parameters."""
    return _command.list_effects()


def headless_window(width=512, height=512, backend="auto"):
    """A render window that needs no X display: backend "auto" (EGL where a
    context can be made, else OSMesa; VTKFX_HEADLESS=egl|osmesa picks), "egl"
    or "osmesa". After its first render, GetBackendInUse() and
    GetDisplayDescription() say which drew (headless_backend() for the
    process). Where this process loaded VTK's OpenGL library first, auto is
    EGL (OSMesa cannot work then). Raises ValueError for another backend
    name, and RuntimeError naming the fix for OSMesa in that order."""
    if backend not in ("auto", "egl", "osmesa"):
        raise ValueError("headless_window: backend %r (valid: auto, egl, osmesa)" % (backend,))
    if backend == "auto":
        import os

        backend = os.environ.get("VTKFX_HEADLESS", "auto")
        if backend not in ("egl", "osmesa") and _loading.vtk_gl_loaded_first():
            backend = "egl"  # VTK's OpenGL came first: OSMesa cannot work here, EGL can
    _loading.check_headless_order(backend)
    headless = _loading.load_headless()
    window_class = headless.vtkFXOffscreenRenderWindow
    window = window_class.NewHeadless(window_class.GetBackendFromString(backend))
    window.SetSize(width, height)
    return window


def headless_backend():
    """The backend this process's headless windows draw with: "egl",
    "osmesa", or "auto" before the first one has drawn."""
    headless = _loading.load_headless()
    window_class = headless.vtkFXOffscreenRenderWindow
    return window_class.GetBackendAsString(window_class.GetProcessBackend())


def float_capture(renderer):
    """Puts a vtkFXFloatCapturePass around what the renderer draws (its pass,
    or VTK's render steps) and returns it; after a render, read_float gives
    the linear, unclamped colour."""
    import vtkfx
    from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass

    capture = vtkfx.vtkFXFloatCapturePass()
    current = renderer.GetPass()
    capture.SetDelegatePass(current if current is not None else vtkRenderStepsPass())
    renderer.SetPass(capture)
    return capture


def read_float(capture, depth=False):
    """The last capture as a numpy array: (height, width, 4) RGBA rows from
    the bottom (GL's order), or (height, width) window-space depths."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkFloatArray

    array = vtkFloatArray()
    (capture.GetDepthArray if depth else capture.GetRGBAArray)(array)
    shape = (capture.GetCaptureHeight(), capture.GetCaptureWidth())
    values = vtk_to_numpy(array).copy()
    return values.reshape(shape if depth else shape + (4,))


def vedo_headless(plotter):
    """Moves a vedo Plotter made with offscreen=True into a headless window
    (OSMesa) before it draws anything: vedo builds VTK's own window, which
    needs an X display. Returns the plotter."""
    old = plotter.window
    window = headless_window(*old.GetSize())
    # its context now: vedo turns VTK's messages off, so a window that cannot draw would
    # otherwise give black pictures without a word
    window.Initialize()
    if window.GetGLFailed():
        raise RuntimeError("vtkfx.vedo_headless: the headless window cannot draw: " +
                           window.GetGLFailureReason())
    for renderer in plotter.renderers:
        # off the old window first: its destructor would unset the renderers' window
        old.RemoveRenderer(renderer)
        window.AddRenderer(renderer)
    plotter.window = window
    return plotter


class Picture:
    """A picture as PNG bytes (``png``), which Jupyter shows inline (``_repr_png_``);
    ``save(path)`` writes it; ``width`` and ``height`` in pixels."""

    def __init__(self, png, width, height):
        self.png = png
        self.width = width
        self.height = height

    def _repr_png_(self):
        return self.png

    def save(self, path):
        with open(path, "wb") as out:
            out.write(self.png)

    def __repr__(self):
        return "<vtkfx.Picture %dx%d, %d bytes of PNG>" % (self.width, self.height, len(self.png))


def display(view, width=None, height=None):
    """The picture of ``view`` for a notebook, drawn now: a vtkRenderWindow as it is (resized
    to width x height where given), a vtkRenderer in its window or, where it has none, alone
    in a window of width x height (default 400 x 300: headless without a DISPLAY, VTK's own
    off screen with one), or a vedo Plotter (its window: vedo_headless first for no display).
    Returns a Picture, which Jupyter shows inline."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkWindowToImageFilter

    made = None
    if isinstance(view, vtkRenderer):
        window = view.GetRenderWindow()
        if window is None:
            import os

            if os.environ.get("DISPLAY") and not os.environ.get("VTKFX_HEADLESS"):
                # a process with a display draws in VTK's own windows (X, off screen): one
                # backend a process, and VTK's X windows may be there already
                # (Documentation/headless-rendering.md)
                made = window = vtkRenderWindow()
                window.SetOffScreenRendering(1)
                window.SetMultiSamples(0)
                window.SetSize(width or 400, height or 300)
            else:
                made = window = headless_window(width or 400, height or 300)
            window.AddRenderer(view)
    elif isinstance(view, vtkRenderWindow):
        window = view
    elif isinstance(getattr(view, "window", None), vtkRenderWindow):  # a vedo Plotter
        window = view.window
    else:
        raise TypeError("vtkfx.display: a vtkRenderWindow, a vtkRenderer or a vedo Plotter, "
                        "not %s" % type(view).__name__)
    if made is None and width and height:
        window.SetSize(width, height)
    window.Render()
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.WriteToMemoryOn()
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
    size = window.GetSize()
    picture = Picture(vtk_to_numpy(writer.GetResult()).tobytes(), size[0], size[1])
    if made is not None:
        made.RemoveRenderer(view)  # the renderer is the caller's: free for another window
        made.Finalize()
    return picture

