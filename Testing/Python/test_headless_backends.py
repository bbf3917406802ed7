"""Headless backends from Python: headless_window(backend=...) draws through
EGL and through OSMesa (one backend a process, so each in a child process),
headless_backend() says which, "auto" is EGL where a context can be made (Mesa's
surfaceless platform here), and both draw the same lit sphere pixel for pixel
(llvmpipe behind both)."""
import os
import subprocess
import sys
import unittest

CHILD = r"""
import sys
import vtkfx
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

backend = sys.argv[1]
assert vtkfx.headless_backend() == "auto", vtkfx.headless_backend()
source = vtkSphereSource()
source.SetThetaResolution(48)
source.SetPhiResolution(48)
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(source.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetSpecular(0.5)
renderer = vtkRenderer()
renderer.AddActor(actor)
renderer.SetBackground(0.2, 0.4, 0.6)
window = vtkfx.headless_window(64, 64, backend=backend)
window.AddRenderer(renderer)
window.Render()
pixels = vtkUnsignedCharArray()
window.GetRGBACharPixelData(0, 0, 63, 63, 0, pixels)
print(vtkfx.headless_backend(), window.GetBackendInUse(), window.GetDisplayDescription())
print(",".join(str(pixels.GetValue(i)) for i in range(pixels.GetNumberOfValues())))
"""


def draw(backend):
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("VTKFX_HEADLESS", None)
    done = subprocess.run([sys.executable, "-c", CHILD, backend], env=env,
                          capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        raise AssertionError("%s: exit %d\n%s" % (backend, done.returncode, done.stderr))
    said, pixels = done.stdout.strip().split("\n")
    return said.split(" ", 2), [int(v) for v in pixels.split(",")], done.stderr


BUILT = os.environ.get("VTKFX_TEST_BACKENDS", "egl,osmesa").split(",")
# the window's refusal of EGL where libOSMesa is linked and Mesa is 25 or later (Debian 13)
DISPATCH = "do not share their GL dispatch"


class Backends(unittest.TestCase):
    def test_each_backend_draws_and_says_so(self):
        drawn = {}
        egl = "egl" in BUILT
        for backend in [b for b in ("egl", "osmesa") if b in BUILT] + ["auto"]:
            (process, code, display), pixels, errors = draw(backend)
            if backend == "egl" and int(code) == 0 and DISPATCH in errors:
                egl = False  # refused with its cause, nothing drawn: auto must take OSMesa
                print("EGL refused here (Mesa 25's OSMesa keeps its own GL dispatch)")
                continue
            wanted = backend if backend != "auto" else ("egl" if egl else "osmesa")
            self.assertEqual(process, wanted)
            self.assertEqual(int(code), 1 if process == "egl" else 2)
            self.assertTrue(display.startswith("EGL, " if process == "egl" else "OSMesa"), display)
            drawn[backend] = pixels
        first = "egl" if egl else "osmesa"
        self.assertEqual(len(drawn[first]), 64 * 64 * 4)
        lit = sum(1 for i in range(0, len(drawn[first]), 4) if drawn[first][i] > 200)
        self.assertGreater(lit, 100)  # the sphere's highlight, not only the background
        if egl and "osmesa" in drawn:
            differing = sum(1 for a, b in zip(drawn["egl"], drawn["osmesa"]) if a != b)
            self.assertEqual(differing, 0, "EGL and OSMesa differ in %d channel values" % differing)
        self.assertEqual(drawn["auto"], drawn[first])

    def test_vedo_headless_raises_where_the_window_cannot_draw(self):
        # vedo turns VTK's messages off: a window that cannot draw must say so as an exception
        code = ("import vtkfx, vedo\n"
                "plotter = vedo.Plotter(offscreen=True, size=(32, 32))\n"
                "try:\n    vtkfx.vedo_headless(plotter)\n"
                "except RuntimeError as refused:\n    print('raised:', refused)\n")
        env = dict(os.environ, VTKFX_HEADLESS="egl", VTKFX_EGL_LIBRARY="/nonexistent/libEGL.so.1")
        env.pop("DISPLAY", None)
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                              text=True, timeout=120)
        self.assertIn("raised: vtkfx.vedo_headless: the headless window cannot draw: the headless "
                      "backend egl cannot be used: /nonexistent/libEGL.so.1 cannot be loaded",
                      done.stdout, done.stderr)

    def test_an_unknown_backend_is_a_value_error(self):
        import vtkfx

        with self.assertRaises(ValueError) as raised:
            vtkfx.headless_window(8, 8, backend="glx")
        self.assertIn("valid: auto, egl, osmesa", str(raised.exception))


if __name__ == "__main__":
    unittest.main()
