#include "vtkFXCookieEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkFXImageReader.h" // map=FILE
#include "vtkImageData.h"     // the map
#include "vtkLight.h"         // the light's frame
#include "vtkMath.h"          // degrees
#include "vtkMatrix4x4.h"     // the light's frame
#include "vtkNew.h"           // matrices
#include "vtkObjectFactory.h" // for vtkStandardNewMacro
#include "vtkTextureObject.h" // the wrap modes

#include <cmath> // tan

vtkStandardNewMacro(vtkFXCookieEffect);

namespace
{
enum Uniform
{
  FrameUniform = 2, // after vtkFXLightTextureEffect's
  SpotUniform
};

bool IsSpot(vtkLight* light)
{
  return light->GetPositional() && light->GetConeAngle() < 90.0;
}
}

//------------------------------------------------------------------------------
vtkFXCookieEffect::vtkFXCookieEffect()
{
  this->Uniforms.SetSuffixes({ "light", "map", "frame", "spot" });
}

vtkFXCookieEffect::~vtkFXCookieEffect() = default;

//------------------------------------------------------------------------------
void vtkFXCookieEffect::SetUp(double x, double y, double z)
{
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || x * x + y * y + z * z == 0.0)
  {
    vtkErrorMacro(<< "cookie: up must be a finite direction, not " << x << ", " << y << ", " << z
                  << " (kept " << this->Up[0] << ", " << this->Up[1] << ", " << this->Up[2] << ")");
    return;
  }
  if (x != this->Up[0] || y != this->Up[1] || z != this->Up[2])
  {
    this->Up[0] = x;
    this->Up[1] = y;
    this->Up[2] = z;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
std::string vtkFXCookieEffect::RefuseLight(vtkLight* light) const
{
  if (light->GetPositional() && light->GetConeAngle() >= 90.0)
  {
    return "its light is a point light (positional, cone angle 90 degrees or more), whose "
           "cookie would be a cube map: a cookie needs a directional or a spot light";
  }
  double p[3], f[3];
  light->GetTransformedPosition(p);
  light->GetTransformedFocalPoint(f);
  if (p[0] == f[0] && p[1] == f[1] && p[2] == f[2])
  {
    return "its light's position and focal point are the same point: it has no direction";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkFXCookieEffect::GetLightFrame(vtkLight* light, vtkMatrix4x4* frame) const
{
  if (!light || !frame || !this->RefuseLight(light).empty())
  {
    return false;
  }
  double p[3], f[3], w[3], up[3] = { this->Up[0], this->Up[1], this->Up[2] };
  light->GetTransformedPosition(p);
  light->GetTransformedFocalPoint(f);
  double length = 0;
  for (int k = 0; k < 3; ++k)
  {
    w[k] = f[k] - p[k];
    length += w[k] * w[k];
  }
  length = std::sqrt(length);
  for (double& c : w)
  {
    c /= length;
  }
  if (vtkMatrix4x4* moves = light->GetTransformMatrix()) // a light that follows the camera
  {
    const double u4[4] = { up[0], up[1], up[2], 0.0 };
    double t[4];
    moves->MultiplyPoint(u4, t);
    up[0] = t[0];
    up[1] = t[1];
    up[2] = t[2];
  }
  // v: Up without its part along the light (or the first axis that is not along it)
  double v[3];
  auto across = [&](const double a[3]) {
    const double along = a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
    double n = 0;
    for (int k = 0; k < 3; ++k)
    {
      v[k] = a[k] - along * w[k];
      n += v[k] * v[k];
    }
    n = std::sqrt(n);
    const double scale = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 1e-6 * scale))
    {
      return false;
    }
    for (double& c : v)
    {
      c /= n;
    }
    return true;
  };
  if (!across(up))
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double e[3] = { axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0 };
      if (across(e))
      {
        break;
      }
    }
  }
  // u = w x v: to the right, seen from the light with v up
  const double u[3] = { w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2],
    w[0] * v[1] - w[1] * v[0] };
  const bool spot = IsSpot(light);
  // a spot's map spans its cone: q.x / q.w = 1/2 at the cone's edge along u
  const double scale = spot
    ? 1.0 / (2.0 * std::tan(vtkMath::RadiansFromDegrees(light->GetConeAngle())))
    : 1.0 / this->Size;
  const double* o = spot ? p : f; // the light, or the centre of the repeating map
  const double* rows[3] = { u, v, w };
  for (int r = 0; r < 3; ++r)
  {
    const double s = r < 2 ? scale : 1.0;
    double offset = 0;
    for (int k = 0; k < 3; ++k)
    {
      frame->SetElement(r, k, s * rows[r][k]);
      offset -= s * rows[r][k] * o[k];
    }
    frame->SetElement(r, 3, offset);
  }
  for (int k = 0; k < 3; ++k)
  {
    frame->SetElement(3, k, spot ? w[k] : 0.0);
  }
  frame->SetElement(3, 3, spot ? -(w[0] * p[0] + w[1] * p[1] + w[2] * p[2]) : 1.0);
  return true;
}

//------------------------------------------------------------------------------
std::string vtkFXCookieEffect::FactorCode(const std::string& p, std::string& declarations) const
{
  declarations += "uniform mat4 " + p + "frame;\nuniform int " + p + "spot;\n";
  // the book's projective lookup; a spot's light stops at its map's edges and behind it
  return "  vec4 q = " + p +
    "frame * vec4(P, 1.0);\n  vec2 uv = q.xy / q.w + 0.5;\n  vec4 t = " + this->Lookup(p, "uv") +
    ";\n  vec3 f = t.rgb * t.a;\n  if (" + p +
    "spot != 0 && !(q.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && "
    "all(lessThanEqual(uv, vec2(1.0)))))\n  {\n    f = vec3(0.0);\n  }\n";
}

//------------------------------------------------------------------------------
bool vtkFXCookieEffect::SetLightUniforms(
  vtkActor* actor, vtkRenderer* renderer, vtkLight* light, vtkMatrix4x4* viewFromWorld)
{
  vtkNew<vtkMatrix4x4> frame, worldFromView, frameFromView;
  this->GetLightFrame(light, frame);
  vtkMatrix4x4::Invert(viewFromWorld, worldFromView);
  vtkMatrix4x4::Multiply4x4(frame, worldFromView, frameFromView);
  this->Uniforms.SetMatrix(FrameUniform, frameFromView);
  const bool spot = IsSpot(light);
  this->Uniforms.Set(SpotUniform, spot ? 1 : 0);
  // a directional light's map repeats across it; a spot's ends at its edges
  const int wrap = spot ? vtkTextureObject::ClampToEdge : vtkTextureObject::Repeat;
  return this->BindImage(actor, renderer, wrap, wrap, MapUniform);
}

//------------------------------------------------------------------------------
void vtkFXCookieEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Up: " << this->Up[0] << ", " << this->Up[1] << ", " << this->Up[2] << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeCookie(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXCookieEffect>::New();
  if (const std::string* file = p.Find("map"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect cookie:map"));
  }
  effect->SetLightIndex(static_cast<int>(NumberOf(p, "light", effect->GetLightIndex())));
  effect->SetSize(NumberOf(p, "size", effect->GetSize()));
  effect->SetUp(VectorOf(p, "up", effect->GetUp()).data());
  effect->SetFilter(
    ChoiceOf(p, "filter", vtkFXCookieEffect::GetFilterAsString(effect->GetFilter())) == "linear"
      ? vtkFXCookieEffect::Linear
      : vtkFXCookieEffect::Mipmap);
  return effect;
}
}

Description CookieDescription()
{
  return { "cookie",
    "cookies (book chapter 23): a light's colour times an image projected along it (repeating "
    "across a directional light, spanning a spot light's cone)",
    { File("map", "none",
        "the cookie (PNG, JPEG, EXR, TIFF): its RGB times its alpha multiplies the light"),
      Integer("light", "-1",
        "the light's place in the renderer's lights, from 0; -1: the key light (the brightest)", -1,
        1000000, 8),
      Number("size", "1",
        "a directional light's map width in world units (it repeats); a spot's spans its cone",
        1e-30, 1e30, 10),
      Numbers("up", "0,1,0", "the map's up direction X,Y,Z, made perpendicular to the light", 3,
        -1e30, 1e30),
      Choice("filter", "mipmap", "through mipmaps or bilinear from the full image",
        { "mipmap", "linear" }) },
    MakeCookie,
    { "--source", "plane:size=4,resolution=32", "--camera-position", "0,-3,4", "--light",
      "positional:pos=0,0,3,focal-point=0,0,0,cone-angle=40", "--effect",
      "cookie:map={data}/cookie_window.png" } };
}
}
