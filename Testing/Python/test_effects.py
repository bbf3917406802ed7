"""Each effect and pass from plain vtkmodules Python, through vtkfx's
Pythonic layer, checked by float readback against its model at a few pixels.

Run headless (VTKFX_TEST_WINDOW unset) or in VTK's X window (=x, on the
suite's Xvfb). Models, with a sphere of radius 100 px centred in 200x200 and
the pixel centre at distance d px from the middle, r = d / 100:
- silhouette: opacity' = min(1, opacity / (V.N)^p), V.N = sqrt(1 - r^2);
- toon: the lit colour where N.L >= threshold, black outline where V.N is
  below the thickness; no highlight with specular alpha 0;
- two-sided: a plane seen from behind shows its back material (lighting off);
- cutaway: the cut half shows the background (back faces culled);
- OIT: two planes, red behind blue, opacity 0.5 each over black: weighted
  with w = 1 gives (sum c a / sum a)(1 - prod(1 - a)) = (0.375, 0, 0.375);
  per-pixel lists and depth peeling give blue over red = (0.25, 0, 0.5);
- translucent body: a black sphere over white shows exp(-sigma t), t = sqrt(1 - r^2);
- outline pass: a 2 px line centred on the outermost pixel of the silhouette:
  that pixel in the outline colour, the next one out half covered;
- planar shadow: a ball of radius 0.2 at height 0.5 under a 45-degree sun
  shades the white ground 0.5 around the point 0.5 away from under it.
"""
import math
import unittest

import vtkfx_test_scene as ts  # imports vtkfx first

import vtkfx


def centre_of(px):
    return (px + 0.5 - 100) / 100.0


class Effects(unittest.TestCase):
    def test_silhouette_follows_its_formula(self):
        a = ts.actor(ts.sphere(), opacity=0.2, lighting=False)
        a.GetProperty().BackfaceCullingOn()
        effect = vtkfx.add_effect(a, "silhouette", exponent=2, cosine_tolerance=2e-4)
        self.assertEqual(effect.GetExponent(), 2)
        self.assertEqual(effect.GetCosineTolerance(), 2e-4)
        r = ts.scene(a)
        rgba = ts.render(r, ts.window(r))
        for px in (100, 150, 180, 186):
            vn = math.sqrt(1 - centre_of(px) ** 2)
            model = min(1.0, 0.2 / vn ** 2)
            self.assertAlmostEqual(rgba[100, px, 0], model, delta=0.01, msg="x=%d" % px)
        self.assertEqual(vtkfx.effects(a), [effect])

    def test_the_accuracy_budget_picks_the_method_and_the_frame_says_which(self):
        # a 150 x 150 sphere in 200 x 200 pixels: about a triangle a pixel; alpha' per vertex
        # (bound about 0.1 at opacity 0.3) only once the tolerance allows it
        a = ts.actor(ts.sphere(150), opacity=0.3, lighting=False)
        a.GetProperty().BackfaceCullingOn()
        vtkfx.add_effect(a, "silhouette", mode="auto")
        r = ts.scene(a)
        w = ts.window(r)
        self.assertEqual(vtkfx.frame_report(r), [], "no frame drawn yet")
        ts.render(r, w)
        (entry,) = vtkfx.frame_report(r)
        self.assertIs(entry["subject"], a)
        self.assertEqual((entry["what"], entry["mode"]), ("silhouette", "fragment, V.N per vertex"))
        self.assertAlmostEqual(entry["tolerance"], 1 / 255)
        self.assertTrue(entry["within"])
        report = vtkfx.set_tolerance(r, tolerance=0.25)
        self.assertEqual(report.GetTolerance(), 0.25)
        rgba = ts.render(r, w)
        (entry,) = vtkfx.frame_report(r)
        self.assertEqual(entry["mode"], "vertex")
        self.assertLess(1 / 255, entry["bound"])
        self.assertLessEqual(entry["bound"], 0.25)
        for px in (100, 150, 180, 190):
            model = min(1.0, 0.3 / math.sqrt(1 - centre_of(px) ** 2))
            self.assertAlmostEqual(rgba[100, px, 0], model, delta=entry["bound"], msg="x=%d" % px)
        vtkfx.set_tolerance(r, 0)
        ts.render(r, w)
        self.assertEqual(vtkfx.frame_report(r)[0]["mode"], "fragment")
        for bad in (-0.1, 1.5, float("nan"), "loose"):
            with self.assertRaises(ValueError):
                vtkfx.set_tolerance(r, bad)
        self.assertEqual(report.GetTolerance(), 0.0, "a refused tolerance changes nothing")

    def test_toon_bands_and_outline(self):
        a = ts.actor(ts.sphere(), color=(1, 0, 0))
        vtkfx.add_effect(a, "toon", lit=(1, 0, 0), unlit=(0.2, 0, 0), specular=(1, 1, 1, 0),
                         threshold=0.5, lit_thickness=0.1, unlit_thickness=0.1)
        r = ts.scene(a)
        rgba = ts.render(r, ts.window(r))
        # the headlight: N.L = V.N = sqrt(1 - r^2)
        centre = rgba[100, 100, :3]
        self.assertTrue(all(abs(c - m) < 1e-4 for c, m in zip(centre, (1, 0, 0))), centre)
        band = rgba[100, 100 + 90, :3]  # r = 0.905: N.L = 0.43 < 0.5, V.N > 0.1: unlit band
        self.assertTrue(all(abs(c - m) < 1e-4 for c, m in zip(band, (0.2, 0, 0))), band)
        rim = rgba[100, 199, :3]  # r = 0.995: V.N = 0.1 - outline
        self.assertTrue(all(c < 1e-4 for c in rim), rim)

    def test_two_sided_back_material(self):
        a = ts.actor(ts.plane(0.0), color=(0.3, 0.8, 0.5), lighting=False)
        vtkfx.add_effect(a, "two-sided", back_diffuse=(0.8, 0.2, 0.3))
        r = ts.scene(a)
        r.GetActiveCamera().Azimuth(180)  # look at the back
        r.ResetCameraClippingRange()
        rgba = ts.render(r, ts.window(r))
        for c, m in zip(rgba[100, 100, :3], (0.8, 0.2, 0.3)):
            self.assertAlmostEqual(c, m, delta=1e-3)

    def test_skylight_gives_the_sky_facing_up_and_the_ground_facing_down(self):
        # the plane's normal is +z: up along it sees the sky, against it the ground
        for up, sky in (((0, 0, 3), (0.4, 0.6, 1.0)), ((0, 0, -1), (0.5, 0.3, 0.1))):
            a = ts.actor(ts.plane(0.0), color=(0.5, 0.5, 0.5), lighting=False)
            vtkfx.add_effect(a, "skylight", upper=(0.4, 0.6, 1.0), lower=(0.5, 0.3, 0.1), up=up)
            r = ts.scene(a)
            rgba = ts.render(r, ts.window(r))
            for c, m in zip(rgba[100, 100, :3], sky):
                self.assertAlmostEqual(c, 0.5 * m, delta=1e-4)

    def test_fresnel_head_on_is_the_head_on_reflectance(self):
        # VTK's headlight on a plane seen head-on in a parallel view: V = L = H,
        # so the highlight is f0 = ((n - 1) / (n + 1))^2 of VTK's in both modes
        for mode in ("schlick", "exact"):
            a = ts.actor(ts.plane(0.0), color=(0.2, 0.2, 0.2))
            a.GetProperty().SetSpecular(1.0)
            a.GetProperty().SetSpecularColor(1, 1, 1)
            vtkfx.add_effect(a, "fresnel", mode=mode, index=2.0)
            r = ts.scene(a)
            rgba = ts.render(r, ts.window(r))
            f0 = ((2.0 - 1) / (2.0 + 1)) ** 2
            for c in rgba[100, 100, :3]:
                self.assertAlmostEqual(c, 0.2 + f0, delta=1e-4)

    def test_cutaway_discards_the_cut_half(self):
        a = ts.actor(ts.sphere(), color=(0.2, 0.6, 1), lighting=False)
        vtkfx.add_effect(a, "cutaway", plane=(1, 0, 0, 0), culling="back")
        r = ts.scene(a)
        rgba = ts.render(r, ts.window(r))
        for c, m in zip(rgba[100, 50, :3], (0.2, 0.6, 1)):
            self.assertAlmostEqual(c, m, delta=1e-5)
        self.assertTrue(all(abs(c) < 1e-6 for c in rgba[100, 150, :3]), rgba[100, 150])

    def test_a_follower_draws_its_effects_too(self):
        # vtkFollower (vedo's Mesh is one) draws through a device actor that is
        # in no renderer: the renderer-dependent uniforms must still be set.
        from vtkmodules.vtkRenderingCore import vtkFollower

        s = ts.sphere()
        a = vtkFollower()
        a.SetMapper(ts.actor(s).GetMapper())
        a.GetProperty().SetColor(0.2, 0.6, 1)
        a.GetProperty().LightingOff()
        vtkfx.add_effect(a, "cutaway", plane=(1, 0, 0, 0), culling="back")
        r = ts.scene(a)
        rgba = ts.render(r, ts.window(r))
        self.assertAlmostEqual(rgba[100, 50, 2], 1.0, delta=1e-5)
        self.assertTrue(all(abs(c) < 1e-6 for c in rgba[100, 150, :3]), rgba[100, 150])

    def test_display_gives_the_picture_a_notebook_shows(self):
        # vtkfx.display: the renderer drawn alone in a headless window and given back, the
        # PNG (Jupyter's _repr_png_) of that size with the effect's pixels in it
        from vtkmodules.vtkIOImage import vtkPNGReader

        a = ts.actor(ts.sphere(), color=(1, 0, 0))
        vtkfx.add_effect(a, "toon", lit=(0, 1, 0), specular=(1, 1, 1, 0))
        r = ts.scene(a)
        picture = vtkfx.display(r, 64, 48)
        self.assertIsNone(r.GetRenderWindow(), "the renderer is given back")
        self.assertEqual((picture.width, picture.height), (64, 48))
        self.assertEqual(picture._repr_png_()[:8], b"\x89PNG\r\n\x1a\n")
        reader = vtkPNGReader()
        reader.SetMemoryBuffer(picture.png)
        reader.SetMemoryBufferLength(len(picture.png))
        reader.Update()
        image = reader.GetOutput()
        self.assertEqual(image.GetDimensions()[:2], (64, 48))
        centre = [image.GetScalarComponentAsDouble(32, 24, 0, k) for k in range(3)]
        self.assertEqual(centre, [0, 255, 0], "toon's lit colour, not the actor's red")
        with self.assertRaises(TypeError):
            vtkfx.display("not a view")

    def test_translucent_body_reads_its_thickness_back(self):
        # a black, unlit sphere over white along parallel rays: the picture is
        # exp(-sigma t), t = 2 sqrt(R^2 - x^2) = sqrt(1 - r^2) for R = 0.5
        a = ts.actor(ts.sphere(), color=(0, 0, 0), lighting=False)
        effect = vtkfx.add_effect(a, "translucent-body", sigma=1.5)
        self.assertEqual(effect.GetMode(), effect.Exact)
        self.assertTrue(a.GetForceTranslucent())  # drawn, and measured, in the translucent step
        r = ts.scene(a)
        r.SetBackground(1, 1, 1)
        vtkfx.set_pass(r, "oit", method="lists")  # any vtkfx chain measures the bodies
        rgba = ts.render(r, ts.window(r))
        for px in (100, 150, 180):
            t = math.sqrt(1 - centre_of(px) ** 2)
            self.assertAlmostEqual(rgba[100, px, 0], math.exp(-1.5 * t), delta=1e-3,
                                   msg="x=%d" % px)
        culled = ts.actor(ts.sphere())
        culled.GetProperty().BackfaceCullingOn()
        with self.assertRaisesRegex(ValueError, r"needs both faces, not back-face culling"):
            vtkfx.add_effect(culled, "translucent-body")

    def test_a_cut_translucent_body_is_as_thick_as_the_kept_part(self):
        # the cutaway first: the plane z > 0 takes the near half, so the rays
        # enter through the cut and cross half the chord, sqrt(1 - r^2) / 2
        a = ts.actor(ts.sphere(), color=(0, 0, 0), lighting=False)
        vtkfx.add_effect(a, "cutaway", plane=(0, 0, 1, 0))
        vtkfx.add_effect(a, "translucent-body", sigma=1.5)
        r = ts.scene(a)
        r.SetBackground(1, 1, 1)
        vtkfx.set_pass(r, "oit", method="lists")
        rgba = ts.render(r, ts.window(r))
        for px in (100, 150, 180):
            t = math.sqrt(1 - centre_of(px) ** 2) / 2
            self.assertAlmostEqual(rgba[100, px, 0], math.exp(-1.5 * t), delta=1e-3,
                                   msg="x=%d" % px)

    def test_sphere_impostors_from_python(self):
        # a point drawn as a sphere of radius 0.25 (50 px) along parallel rays:
        # white inside its outline, black outside
        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        from vtkmodules.vtkRenderingCore import vtkActor
        points = vtkPoints()
        points.InsertNextPoint(0, 0, 0)
        cloud = vtkPolyData()
        cloud.SetPoints(points)
        mapper = vtkfx.vtkFXSphereImpostorMapper()
        mapper.SetInputData(cloud)
        mapper.SetRadius(0.25)
        a = vtkActor()
        a.SetMapper(mapper)
        a.GetProperty().LightingOff()
        r = ts.scene(a)
        rgba = ts.render(r, ts.window(r))
        self.assertEqual(mapper.GetNumberOfSpheres(), 1)
        for px in (20, 60, 100, 130, 147, 153, 190):
            inside = abs(centre_of(px)) < 0.5  # centre_of: 1 is the window's half width
            if abs(abs(centre_of(px)) - 0.5) < 0.02:
                continue  # the outline's pixels
            self.assertEqual(rgba[100, px, 0], 1.0 if inside else 0.0, msg="x=%d" % px)

    def test_sphere_shadows_from_python(self):
        # a sphere of radius 0.2 at height 0.5 straight under a light of
        # radius 0.02 rad: the ground under it in its umbra, far from it lit
        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        from vtkmodules.vtkRenderingCore import vtkActor, vtkLight
        points = vtkPoints()
        points.InsertNextPoint(0, 0, 0.5)
        cloud = vtkPolyData()
        cloud.SetPoints(points)
        mapper = vtkfx.vtkFXSphereImpostorMapper()
        mapper.SetInputData(cloud)
        mapper.SetRadius(0.2)
        ball = vtkActor()
        ball.SetMapper(mapper)
        ground = ts.actor(ts.plane(0.0))
        ground.GetProperty().SetAmbient(0)
        shadows = vtkfx.add_effect(ground, "sphere-shadows")
        shadows.AddCaster(ball)  # the ball itself is not drawn: the ground only
        shadows.SetLightRadius(0.02)
        r = ts.scene(ground)
        light = vtkLight()  # directional, straight down
        light.SetPosition(0, 0, 1)
        light.SetFocalPoint(0, 0, 0)
        r.AddLight(light)
        rgba = ts.render(r, ts.window(r))
        self.assertEqual(shadows.GetNumberOfSpheres(), 1)
        self.assertLess(rgba[100, 100, 0], 1e-3)  # under it: the umbra
        self.assertAlmostEqual(rgba[100, 195, 0], 1.0, delta=1e-3)  # x = 0.48: lit

    def test_spherical_texture_from_an_image_a_file_and_a_texture(self):
        # a 4 x 1 float map, one colour a column: the map's longitude u = atan2(y, x) / 2 pi at
        # the sphere's point under the pixel, read bilinearly (repeat: column -1 is column 3)
        import os
        import tempfile

        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkIOImage import vtkPNGWriter
        from vtkmodules.vtkRenderingCore import vtkTexture

        columns = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0)]
        image = vtkImageData()
        image.SetDimensions(4, 1, 1)
        image.AllocateScalars(10, 3)  # VTK_FLOAT
        for i, c in enumerate(columns):
            for k in range(3):
                image.GetPointData().GetScalars().SetComponent(i, k, c[k])

        def model(px, py):
            x, y = (px + 0.5 - 100) / 200.0, (py + 0.5 - 100) / 200.0
            u = math.atan2(y, x) / (2 * math.pi)
            t = u * 4 - 0.5
            i = math.floor(t)
            a = t - i
            return [(1 - a) * columns[i % 4][k] + a * columns[(i + 1) % 4][k] for k in range(3)]

        png = os.path.join(tempfile.mkdtemp(), "map.png")
        writer = vtkPNGWriter()  # the same map in 8 bits, every value 0 or 1
        writer.SetFileName(png)
        image8 = vtkImageData()
        image8.DeepCopy(image)
        scalars = image8.GetPointData().GetScalars()
        from vtkmodules.vtkCommonCore import vtkUnsignedCharArray

        bytes_ = vtkUnsignedCharArray()
        bytes_.SetNumberOfComponents(3)
        for i in range(4):
            bytes_.InsertNextTuple3(*[255 * scalars.GetComponent(i, k) for k in range(3)])
        image8.GetPointData().SetScalars(bytes_)
        writer.SetInputData(image8)
        writer.Write()
        texture = vtkTexture()
        texture.SetInputData(image)
        for given in (image, png, texture):
            a = ts.actor(ts.sphere(), lighting=False)
            effect = vtkfx.add_effect(a, "spherical-texture", map=given, filter="linear")
            self.assertEqual(effect.GetEffectName(), "spherical-texture")
            r = ts.scene(a)
            rgba = ts.render(r, ts.window(r))
            # an 8-bit texture's bilinear weights are 8-bit fractions on llvmpipe: 1/256 of a
            # colour step
            delta = 5e-3 if given is png else 2e-3
            for px, py in ((150, 100), (100, 150), (40, 60), (130, 30)):
                for c, m in zip(rgba[py, px, :3], model(px, py)):
                    self.assertAlmostEqual(c, m, delta=delta, msg="%r at %d,%d" % (given, px, py))
        a = ts.actor(ts.sphere())
        with self.assertRaisesRegex(ValueError, r"^--effect spherical-texture:map: '/nonexistent"
                                    r"/map.png': no such file$"):
            vtkfx.add_effect(a, "spherical-texture", map="/nonexistent/map.png")
        with self.assertRaisesRegex(ValueError, r"^--effect silhouette:map: takes no image$"):
            vtkfx.add_effect(a, "silhouette", map=image)
        self.assertEqual(vtkfx.effects(a), [])

    def test_bad_parameters_raise_vtkfx_renders_messages(self):
        a = ts.actor(ts.sphere())
        with self.assertRaisesRegex(ValueError, r"^--effect toon:outline-method: 'glow' "
                                    r"\(valid: normal, hull, screen, none\)$"):
            vtkfx.add_effect(a, "toon", outline_method="glow")
        with self.assertRaisesRegex(ValueError, r"unknown effect 'blur'"):
            vtkfx.add_effect(a, "blur")
        with self.assertRaisesRegex(ValueError, r"^--effect silhouette:exponent: -1 is out of range"):
            vtkfx.add_effect(a, "silhouette", exponent=-1)
        self.assertEqual(vtkfx.effects(a), [])

    def test_every_described_effect_is_added_by_its_name(self):
        # the names come from the descriptions: a new effect joins without an edit here
        names = vtkfx.effect_names()
        self.assertGreaterEqual(len(names), 10)
        self.assertEqual(names[:3], ["silhouette", "two-sided", "toon"])
        from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource

        for name in names:
            self.assertIn(name, vtkfx.add_effect.__doc__)
            # texture coordinates too: the effects that read an image through them refuse a
            # mesh without
            a = ts.actor(vtkTexturedSphereSource())
            effect = vtkfx.add_effect(a, name)
            self.assertEqual(effect.GetEffectName(), name)
            self.assertEqual(vtkfx.effects(a), [effect])
        for name in vtkfx.pass_names():
            self.assertIn(name, vtkfx.set_pass.__doc__)


class Passes(unittest.TestCase):
    def two_planes(self):
        red = ts.actor(ts.plane(0.0), color=(1, 0, 0), opacity=0.5, lighting=False)
        blue = ts.actor(ts.plane(0.5), color=(0, 0, 1), opacity=0.5, lighting=False)
        return ts.scene(red, blue)

    def check(self, rgba, model):
        for c, m in zip(rgba[100, 100, :3], model):
            self.assertAlmostEqual(c, m, delta=2e-3)

    def test_oit_weighted_and_lists(self):
        r = self.two_planes()
        vtkfx.set_pass(r, "oit", method="weighted", weight=0)
        w = ts.window(r)
        self.check(ts.render(r, w), (0.375, 0, 0.375))
        r2 = self.two_planes()
        steps = vtkfx.set_pass(r2, "oit", method="lists")
        # the chain: the steps, the bodies' thickness pass (it hands on), the technique
        self.assertEqual(steps.GetTranslucentPass().GetClassName(), "vtkFXBodyThicknessPass")
        oit = steps.GetTranslucentPass().GetTranslucentPass()
        self.assertEqual(oit.GetClassName(), "vtkFXOrderIndependentPass")
        self.check(ts.render(r2, ts.window(r2)), (0.25, 0, 0.5))
        self.assertTrue(oit.GetLastFrameStatistics().IsExact())

    def test_each_oit_method_is_a_pass_of_its_own(self):
        # the wrapped passes, installed by hand as in C++
        r = self.two_planes()
        steps = vtkfx.set_pass(r, "oit", method="weighted")  # the steps and their delegate
        lists = vtkfx.vtkFXPerPixelListPass()
        lists.SetTranslucentPass(steps.GetTranslucentPass().GetTranslucentPass().GetTranslucentPass())
        steps.SetTranslucentPass(lists)
        self.check(ts.render(r, ts.window(r)), (0.25, 0, 0.5))
        self.assertEqual(lists.GetLastFrameStatistics().GetFragments(), 2 * 200 * 200)

    def test_depth_peeling(self):
        r = self.two_planes()
        vtkfx.set_pass(r, "depth-peeling", peels=8)
        self.check(ts.render(r, ts.window(r)), (0.25, 0, 0.5))

    def test_planar_shadow_pass_darkens_the_ground_once(self):
        from vtkmodules.vtkRenderingCore import vtkLight

        ground = ts.actor(ts.plane(0.0), lighting=False)
        ball = ts.actor(ts.sphere(48), color=(1, 0, 0), lighting=False)
        ball.SetScale(0.4)  # radius 0.2
        ball.SetPosition(0.3, 0, 0.5)
        r = ts.scene(ground, ball)
        light = vtkLight()  # directional, from +x and +z at 45 degrees
        light.SetPosition(1, 0, 1)
        light.SetFocalPoint(0, 0, 0)
        r.AddLight(light)
        steps = vtkfx.set_pass(r, "planar-shadow", plane=(0, 0, 1, 0), opacity=0.5)
        self.assertEqual(steps.GetOpaquePass().GetClassName(), "vtkFXPlanarShadowPass")
        rgba = ts.render(r, ts.window(r))
        # the ball's centre casts to x = 0.3 - 0.5 = -0.2 (pixel 60); its
        # shadow spans x -0.48 to 0.08 along the row, the ball x 0.1 to 0.5
        for px in (30, 60, 95):
            self.assertAlmostEqual(rgba[100, px, 0], 0.5, delta=1e-3, msg="x=%d" % px)
        self.assertAlmostEqual(rgba[100, 0, 0], 1.0, delta=1e-3)  # x = -0.4975: past its end, lit
        self.assertAlmostEqual(rgba[180, 60, 0], 1.0, delta=1e-3)  # y = 0.4: beside it
        self.assertAlmostEqual(rgba[100, 160, 1], 0.0, delta=1e-3)  # the red ball

    def test_outline_pass_marks_the_silhouette(self):
        a = ts.actor(ts.sphere(), lighting=False)
        r = ts.scene(a, scale=1.0)  # radius 50 px
        vtkfx.set_pass(r, "outline", width=2, color=(1, 0, 0))
        rgba = ts.render(r, ts.window(r))
        self.assertTrue(all(abs(c - 1) < 1e-5 for c in rgba[100, 100, :3]), rgba[100, 100])
        # A 2 px line centred on the outermost sphere pixel (x = 149, centre at
        # 49.5 px): that pixel fully red, the one outside it half covered.
        edge, outside = rgba[100, 149, :3], rgba[100, 150, :3]
        self.assertTrue(edge[0] > 0.99 and edge[1] < 0.01 and edge[2] < 0.01, edge)
        self.assertAlmostEqual(outside[0], 0.5, delta=0.05, msg=str(outside))
        self.assertLess(outside[1], 0.01, outside)
        with self.assertRaisesRegex(ValueError, r"^--pass outline:width: 300 is out of range"):
            vtkfx.set_pass(r, "outline", width=300)


if __name__ == "__main__":
    unittest.main(verbosity=2)
