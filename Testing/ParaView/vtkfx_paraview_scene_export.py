# The ParaView scene as vtkfx-render takes it, for the tests that draw one scene in both (the
# light-kit cross-checks): imported by the pvbatch scripts (LightsOf, CameraOf: what ParaView
# drew with) and by the host scripts that run vtkfx-render (RenderArgs: the same as options).


def LightsOf(renderer):
    """The switched-on lights, in world coordinates (ParaView's light kit is camera lights)."""
    lights = []
    collection = renderer.GetLights()
    collection.InitTraversal()
    for _ in range(collection.GetNumberOfItems()):
        light = collection.GetNextItem()
        if not light.GetSwitch():
            continue
        p = light.GetTransformedPosition()
        f = light.GetTransformedFocalPoint()
        lights.append({"headlight": bool(light.LightTypeIsHeadlight()),
                       "positional": bool(light.GetPositional()),
                       "direction": [f[i] - p[i] for i in range(3)],
                       "color": list(light.GetDiffuseColor()), "intensity": light.GetIntensity()})
    return lights


def CameraOf(view):
    return {"position": list(view.CameraPosition), "focal": list(view.CameraFocalPoint),
            "up": list(view.CameraViewUp), "angle": view.CameraViewAngle}


def Vector(v):
    return ",".join("%.17g" % x for x in v)


def RenderArgs(scene):
    """vtkfx-render's options for the scene's window, camera and lights."""
    camera = scene["camera"]
    args = ["--size", "%d,%d" % tuple(scene["size"]), "--background", Vector(scene["background"]),
            "--camera-position", Vector(camera["position"]), "--focal-point", Vector(camera["focal"]),
            "--view-up", Vector(camera["up"]), "--view-angle", "%.17g" % camera["angle"]]
    for light in scene["lights"]:
        if light["positional"]:
            raise SystemExit("vtkfx: a positional light in ParaView's scene (not expected)")
        common = "color=%s,intensity=%.17g" % (Vector(light["color"]), light["intensity"])
        if light["headlight"]:
            args += ["--light", "headlight:" + common]
        else:
            args += ["--light", "directional:dir=%s,%s" % (Vector(light["direction"]), common)]
    return args
