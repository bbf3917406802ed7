"""vtkfx: effects of the Wikibook "GLSL Programming/Unity" for VTK polydata.

Every public class of vtkfx::Effects (and, for headless rendering,
vtkfx::Headless) with VTK's Python conventions, and a few one-line switches
whose keyword arguments are vtkfx-render's (``outline_method`` for
``outline-method``), checked with the same messages::

    import vtkfx
    vtkfx.add_effect(actor, "silhouette", exponent=2)
    vtkfx.set_pass(renderer, "oit", method="lists")
    window = vtkfx.headless_window(512, 512)   # no X display needed
    capture = vtkfx.float_capture(renderer)    # after window.Render(): read_float(capture)
    vtkfx.set_tolerance(renderer, 0.5 / 255)   # the accuracy budget; frame_report(renderer)

Headless rendering needs the process's GL lookups to reach OSMesa, which
works only when vtkfx's headless library is loaded before VTK's OpenGL
library: import vtkfx first, or start Python with the ``vtkfx-python``
launcher, which makes it work whatever the import order
(Documentation/python.md). On a display nothing of the kind is needed: the
effects draw in VTK's own windows in any order.
"""
import os as _os

from . import _loading

# Headless (no DISPLAY, or the vtkfx-python launcher): the headless library
# must come before VTK's OpenGL library, so it is loaded first of all.
_HEADLESS_WANTED = bool(_os.environ.get("VTKFX_HEADLESS")) or not _os.environ.get("DISPLAY")
if _HEADLESS_WANTED:
    _loading.load_headless()

from .vtkfxEffects import *  # noqa: E402,F401,F403  the effects, passes, float capture
from ._layer import (  # noqa: E402,F401
    Picture,
    add_effect,
    display,
    effect_names,
    effects,
    float_capture,
    frame_report,
    headless_backend,
    headless_window,
    list_effects,
    pass_names,
    read_float,
    set_pass,
    set_passes,
    set_tolerance,
    vedo_headless,
)

_loading.forget_launcher_preload()


def __getattr__(name):
    # vtkFXOffscreenRenderWindow and the rest of vtkfx::Headless, on first use.
    if name in ("vtkFXOffscreenRenderWindow", "vtkfxHeadless"):
        module = _loading.load_headless()
        return module if name == "vtkfxHeadless" else getattr(module, name)
    raise AttributeError("module 'vtkfx' has no attribute %r" % name)
