"""Where vtkfx's libraries sit in the process's symbol lookup order.

vtkfx::Headless redirects GL lookups to OSMesa (Documentation/headless-rendering.md).
That holds only if libOSMesa and libvtkfxHeadless come before VTK's OpenGL
library (libvtkRenderingOpenGL2 binds glClear and friends when it is loaded).
"""
import importlib
import os
import sys

_headless = None


def mapped(prefix):
    """True when a shared object whose name starts with `prefix` is mapped."""
    try:
        with open("/proc/self/maps") as maps:
            return any(os.path.basename(line.split()[-1]).startswith(prefix)
                       for line in maps if len(line.split()) >= 6)
    except OSError:
        return False


# Whether VTK's OpenGL library was there before vtkfx's headless library came
# (decided when it comes: load_headless). None until then.
_vtk_gl_first = None


def vtk_gl_loaded_first():
    """True when VTK's OpenGL library was (or is now) loaded before vtkfx's
    headless library: headless rendering can then not work in this process."""
    if _vtk_gl_first is not None:
        return _vtk_gl_first
    return mapped("libvtkRenderingOpenGL2") and not mapped("libvtkfxHeadless")


FIX = ("run the script with vtkfx-python (./vtkfx python in a checkout), which loads vtkfx's "
       "headless library first whatever the import order, or import vtkfx before vtkmodules' "
       "rendering modules (and before vedo or pyvista)")


def load_headless():
    """Imports vtkfx::Headless (the OSMesa window); returns its module."""
    global _headless, _vtk_gl_first
    if _headless is None:
        _vtk_gl_first = vtk_gl_loaded_first()
        # RTLD_GLOBAL: libOSMesa and libvtkfxHeadless then serve every library
        # loaded later (libvtkfxEffects' own glGetTexImage included), not
        # only the ones loaded with this module.
        flags = sys.getdlopenflags()
        sys.setdlopenflags(flags | os.RTLD_GLOBAL)
        try:
            # import_module, not "from . import": that asks the package for the attribute
            # first, and the package's __getattr__ comes back here (a RecursionError for the
            # first headless window of a process with a DISPLAY)
            _headless = importlib.import_module(__package__ + ".vtkfxHeadless")
        finally:
            sys.setdlopenflags(flags)
    return _headless


def check_headless_order(backend="osmesa"):
    """Raises RuntimeError naming the fix when headless rendering through
    `backend` cannot work. EGL works in either order: VTK's GL calls and
    GLEW's lookups then go through GLVND, which reaches the EGL context."""
    from vtkmodules.vtkCommonCore import reference

    if backend == "egl":
        load_headless()
        return
    if vtk_gl_loaded_first():
        # VTK's OpenGL library bound its GL calls when it was loaded, before
        # OSMesa was there; a later global OSMesa would fool the C++ check.
        raise RuntimeError(
            "vtkfx: headless rendering cannot work in this process: VTK's OpenGL library "
            "(libvtkRenderingOpenGL2) was loaded before vtkfx's headless library. Fix: " + FIX)
    load_headless()
    why = reference("")
    if not _headless.vtkFXOffscreenRenderWindow.CheckSymbolOrder(why):
        raise RuntimeError(
            "vtkfx: headless rendering cannot work in this process: VTK's OpenGL library was "
            "loaded before vtkfx's headless library (" + str(why).split(". ")[0] + "). Fix: " + FIX)


def forget_launcher_preload():
    """The vtkfx-python launcher preloads the headless libraries; child
    processes (subprocess, multiprocessing) should not inherit that."""
    preload = os.environ.get("VTKFX_PRELOADED")
    if preload and os.environ.get("LD_PRELOAD") == preload:
        del os.environ["LD_PRELOAD"]
