"""Headless and on-screen rendering from Python in every import order, with
and without the vtkfx-python launcher, and the error path of a wrong order.

Each case is a fresh /usr/bin/python3 process (the lookup order is fixed when
a process loads its libraries). A case passes when the process lives, exits 0
and prints the expected line; a crash (a signal) fails it.
Environment: VTKFX_PYTHON_LAUNCHER (vtkfx-python), DISPLAY (the suite's
Xvfb, set by its launcher; the on-screen cases use it, the headless ones run
without), PYTHONPATH (the package).
"""
import os
import subprocess
import unittest

LAUNCHER = os.environ["VTKFX_PYTHON_LAUNCHER"]
DISPLAY = os.environ.get("DISPLAY")

# Draws a red sphere with a toon effect (lit red) in `window` and prints the
# centre pixel: "centre 255 0 0" when the effect and the window work.
SCENE = """
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
s = vtkSphereSource(); m = vtkPolyDataMapper(); m.SetInputConnection(s.GetOutputPort())
a = vtkActor(); a.SetMapper(m); a.GetProperty().SetColor(1, 0, 0)
vtkfx.add_effect(a, "toon", lit=(1, 0, 0), specular=(1, 1, 1, 0))
r = vtkRenderer(); r.AddActor(a)
w = WINDOW
w.AddRenderer(r); w.Render()
px = vtkUnsignedCharArray(); w.GetPixelData(32, 32, 32, 32, 0, px, 0)
print("centre", *[int(px.GetValue(i)) for i in range(3)])
"""
VTK_GL_FIRST = "import vtkmodules.vtkRenderingOpenGL2\nimport vtkfx\n"
VTKFX_FIRST = "import vtkfx\nimport vtkmodules.vtkRenderingOpenGL2\n"
HEADLESS = "vtkfx.headless_window(64, 64)"
ONSCREEN = "vtkRenderWindow(); w.SetSize(64, 64)".replace("; w.", "\nw.")


def run(code, launcher=False, display=None, stdin=None, backend=None):
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.pop("VTKFX_HEADLESS", None)
    if backend:
        env["VTKFX_HEADLESS"] = backend
    if display:
        env["DISPLAY"] = display
    if stdin is not None:
        command = [LAUNCHER if launcher else "/usr/bin/python3", "-"]
    else:
        command = [LAUNCHER if launcher else "/usr/bin/python3", "-c", code]
    done = subprocess.run(command, input=stdin, env=env, capture_output=True, text=True,
                          timeout=120)
    return done.returncode, done.stdout, done.stderr


def scene(window):
    code = SCENE.replace("w = WINDOW\n", "w = " + window + "\n")
    return code


class Headless(unittest.TestCase):
    def assert_red(self, result):
        rc, out, err = result
        self.assertEqual(rc, 0, err)
        self.assertIn("centre 255 0 0", out, err)

    def test_vtkfx_first_works(self):
        self.assert_red(run(VTKFX_FIRST + scene(HEADLESS)))
        # `import vtk` (every VTK module, as older scripts do) after vtkfx
        self.assert_red(run("import vtkfx\nimport vtk\n" + scene(HEADLESS)))

    def test_vtk_gl_first_draws_through_egl(self):
        # VTK's GL calls then go to GLVND's libOpenGL, which reaches an EGL context
        code = VTK_GL_FIRST + scene(HEADLESS) + "print('backend', vtkfx.headless_backend())\n"
        first = run(code)
        if "do not share their GL dispatch" in first[2]:
            # Mesa 25 with libOSMesa linked (Debian 13): EGL refused with its cause, said once
            self.skipTest("EGL refused here: Mesa 25's OSMesa keeps its own GL dispatch")
        self.assert_red(first)
        self.assertIn("backend egl", run(code)[1])
        direct = VTK_GL_FIRST + scene("vtkfx.vtkFXOffscreenRenderWindow(); w.SetSize(64, 64)")
        self.assert_red(run(direct.replace("; w.", "\nw.")))

    def test_vtk_gl_first_raises_naming_the_fix(self):
        code = VTK_GL_FIRST + (
            "try:\n    vtkfx.headless_window(64, 64, backend='osmesa')\n"
            "except RuntimeError as e:\n    print('raised:', e)\n")
        rc, out, err = run(code)
        self.assertEqual(rc, 0, err)
        self.assertIn("raised: vtkfx: headless rendering cannot work in this process", out)
        self.assertIn("vtkfx-python", out)

    def test_vtk_gl_first_direct_window_reports_once_and_lives(self):
        # bypassing the Pythonic layer, through OSMesa: the C++ window reports once, draws nothing
        code = VTK_GL_FIRST + (
            "w = vtkfx.vtkFXOffscreenRenderWindow()\nw.SetSize(8, 8)\nw.Render()\nw.Render()\n"
            "print('failed', w.GetGLFailed())\n")
        rc, out, err = run(code, backend="osmesa")
        self.assertEqual(rc, 0, err)
        self.assertIn("failed True", out)
        # VTK bound its GL calls to libOpenGL: GLEW cannot load GL through OSMesa
        self.assertEqual(err.count("GLEW could not load OpenGL 3.2 through OSMesa"), 1, err)
        self.assertIn("LD_PRELOAD=", err)

    def test_launcher_makes_every_order_work(self):
        self.assert_red(run(VTK_GL_FIRST + scene(HEADLESS), launcher=True))
        self.assert_red(run(VTKFX_FIRST + scene(HEADLESS), launcher=True))

    def test_launcher_reads_stdin_and_children_do_not_inherit_the_preload(self):
        code = VTK_GL_FIRST + scene(HEADLESS) + (
            "import os, subprocess\n"
            "print('child', subprocess.run(['sh', '-c', 'echo ${LD_PRELOAD:-none}'], "
            "capture_output=True, text=True).stdout.strip())\n")
        rc, out, err = run(None, launcher=True, stdin=code)
        self.assertEqual(rc, 0, err)
        self.assertIn("centre 255 0 0", out, err)
        self.assertIn("child none", out)


class OnScreen(unittest.TestCase):
    def test_both_orders_draw_in_vtks_x_window(self):
        self.assertTrue(DISPLAY, "run through the suite's Xvfb launcher (Testing/Support/vtkfx-xvfb.sh)")
        display = DISPLAY
        for order in (VTK_GL_FIRST, VTKFX_FIRST, "import vtk\nimport vtkfx\n"):
            rc, out, err = run(order + scene(ONSCREEN) + "print(w.GetClassName())\n",
                               display=display)
            self.assertEqual(rc, 0, err)
            self.assertIn("centre 255 0 0", out, err)
            self.assertIn("vtkXOpenGLRenderWindow", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
