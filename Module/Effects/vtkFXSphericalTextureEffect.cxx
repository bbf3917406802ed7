#include "vtkFXSphericalTextureEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                       // its mapper, its matrix
#include "vtkCamera.h"                      // the view matrix
#include "vtkFXEffectTexture.h"             // the map as a GL texture
#include "vtkFXImageReader.h"               // map=FILE
#include "vtkFXSphericalTextureFunctions.h" // GLSL: the map's coordinates of a direction
#include "vtkFXSphericalTextureMipmapped.h" // GLSL: the seamless mipmapped lookup
#include "vtkImageData.h"                   // the map
#include "vtkMapper.h"                      // the input's bounds
#include "vtkMath.h"                        // the frame
#include "vtkMatrix4x4.h"                   // data to view
#include "vtkObjectFactory.h"               // for vtkStandardNewMacro
#include "vtkRenderer.h"                    // the camera
#include "vtkTextureObject.h"               // the wrap modes

#include <array> // the parameters
#include <cmath> // std::isfinite

vtkStandardNewMacro(vtkFXSphericalTextureEffect);

namespace
{
enum Uniform
{
  MapUniform,
  CenterUniform,
  Row0Uniform,
  Row1Uniform,
  Row2Uniform
};

bool Finite(double x, double y, double z)
{
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}
}

//------------------------------------------------------------------------------
vtkFXSphericalTextureEffect::vtkFXSphericalTextureEffect()
{
  this->Uniforms.SetSuffixes({ "map", "center", "row0", "row1", "row2" });
}

vtkFXSphericalTextureEffect::~vtkFXSphericalTextureEffect() = default;

//------------------------------------------------------------------------------
void vtkFXSphericalTextureEffect::SetCenter(double x, double y, double z)
{
  if (!Finite(x, y, z))
  {
    vtkErrorMacro(<< "spherical-texture: Center (" << x << ", " << y << ", " << z
                  << ") is not finite; it stays (" << this->Center[0] << ", " << this->Center[1]
                  << ", " << this->Center[2] << ")");
    return;
  }
  this->Center[0] = x;
  this->Center[1] = y;
  this->Center[2] = z;
  this->AutomaticCenter = false;
  this->Modified();
}

void vtkFXSphericalTextureEffect::SetPole(double x, double y, double z)
{
  if (!Finite(x, y, z) || (x == 0 && y == 0 && z == 0))
  {
    vtkErrorMacro(<< "spherical-texture: Pole (" << x << ", " << y << ", " << z
                  << ") must be a finite direction, not zero; it stays (" << this->Pole[0] << ", "
                  << this->Pole[1] << ", " << this->Pole[2] << ")");
    return;
  }
  this->Pole[0] = x;
  this->Pole[1] = y;
  this->Pole[2] = z;
  this->Modified();
}

void vtkFXSphericalTextureEffect::SetPrime(double x, double y, double z)
{
  if (!Finite(x, y, z) || (x == 0 && y == 0 && z == 0))
  {
    vtkErrorMacro(<< "spherical-texture: Prime (" << x << ", " << y << ", " << z
                  << ") must be a finite direction, not zero; it stays (" << this->Prime[0] << ", "
                  << this->Prime[1] << ", " << this->Prime[2] << ")");
    return;
  }
  this->Prime[0] = x;
  this->Prime[1] = y;
  this->Prime[2] = z;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXSphericalTextureEffect::GetFrame(double frame[3][3]) const
{
  double z[3] = { this->Pole[0], this->Pole[1], this->Pole[2] };
  vtkMath::Normalize(z);
  double x[3] = { this->Prime[0], this->Prime[1], this->Prime[2] };
  vtkMath::Normalize(x);
  const double along = vtkMath::Dot(x, z);
  for (int i = 0; i < 3; ++i)
  {
    x[i] -= along * z[i];
  }
  if (vtkMath::Normalize(x) < 1e-6)
  {
    // Prime along Pole: longitude 0 towards the data axis least along the pole
    double axis[3] = { 0, 0, 0 };
    axis[std::abs(z[0]) <= std::abs(z[1]) && std::abs(z[0]) <= std::abs(z[2]) ? 0
        : std::abs(z[1]) <= std::abs(z[2])                                    ? 1
                                                                              : 2] = 1;
    const double a = vtkMath::Dot(axis, z);
    for (int i = 0; i < 3; ++i)
    {
      x[i] = axis[i] - a * z[i];
    }
    vtkMath::Normalize(x);
  }
  double y[3];
  vtkMath::Cross(z, x, y);
  for (int i = 0; i < 3; ++i)
  {
    frame[0][i] = x[i];
    frame[1][i] = y[i];
    frame[2][i] = z[i];
  }
}

//------------------------------------------------------------------------------
void vtkFXSphericalTextureEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  code.RequireView = true; // Context::PositionVC
  code.AddFunction("vtkfxSphericalCoordinates", vtkFXSphericalTextureFunctions);
  code.FragmentDeclarations += "uniform sampler2D " + p + "map;\nuniform vec3 " + p +
    "center;\nuniform vec3 " + p + "row0;\nuniform vec3 " + p + "row1;\nuniform vec3 " + p +
    "row2;\n";
  if (this->Filter == Mipmap)
  {
    code.FragmentDeclarations += vtkFXSphericalTextureMipmapped;
  }
  // 1. the direction from the centre in the map's frame (rows: view to map); 2. the texel;
  // 3. the book's chapter 17: the texel is the material's diffuse and ambient colour, and
  // VTK's lighting that follows keeps the highlight apart
  const std::string lookup = this->Filter == Mipmap ? "vtkfxSphericalMipmapped(" + p + "map, uv)"
                                                    : "textureLod(" + p + "map, uv, 0.0)";
  code.FragmentPreLight += "  { // spherical texture\n    vec3 e = " + context.PositionVC + " - " +
    p + "center;\n    vec2 uv = vtkfxSphericalCoordinates(vec3(dot(" + p + "row0, e), dot(" + p +
    "row1, e), dot(" + p + "row2, e)));\n    vec3 texel = " + lookup +
    ".rgb;\n    diffuseColor *= texel;\n    ambientColor *= texel;\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXSphericalTextureEffect::SetUniforms(vtkShaderProgram*, const std::string&, vtkActor*)
{
  // everything depends on the renderer: SetRendererUniforms
}

//------------------------------------------------------------------------------
void vtkFXSphericalTextureEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  // longitude goes round; the latitudes end at the poles
  if (!this->BindImage(
        actor, renderer, vtkTextureObject::Repeat, vtkTextureObject::ClampToEdge, MapUniform))
  {
    return;
  }

  // data to view: the camera's view matrix times the actor's
  vtkNew<vtkMatrix4x4> toView;
  vtkMatrix4x4::Multiply4x4(
    renderer->GetActiveCamera()->GetModelViewTransformMatrix(), actor->GetMatrix(), toView);
  double c[4] = { this->Center[0], this->Center[1], this->Center[2], 1.0 };
  if (this->AutomaticCenter && actor->GetMapper())
  {
    const double* b = actor->GetMapper()->GetBounds();
    for (int i = 0; i < 3; ++i)
    {
      c[i] = vtkMath::AreBoundsInitialized(b) ? 0.5 * (b[2 * i] + b[2 * i + 1]) : 0.0;
    }
  }
  double centerVC[4];
  toView->MultiplyPoint(c, centerVC);
  this->Uniforms.Set3(CenterUniform, centerVC);
  // view to data: the inverse of the linear part; then data to the map's frame
  vtkNew<vtkMatrix4x4> fromView;
  vtkMatrix4x4::Invert(toView, fromView);
  double frame[3][3];
  this->GetFrame(frame);
  const int rows[3] = { Row0Uniform, Row1Uniform, Row2Uniform };
  for (int r = 0; r < 3; ++r)
  {
    double row[3] = { 0, 0, 0 };
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        row[j] += frame[r][k] * fromView->GetElement(k, j);
      }
    }
    this->Uniforms.Set3(rows[r], row);
  }
}

//------------------------------------------------------------------------------
void vtkFXSphericalTextureEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Center: " << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << "\n";
  os << indent << "AutomaticCenter: " << (this->AutomaticCenter ? "On" : "Off") << "\n";
  os << indent << "Pole: " << this->Pole[0] << ", " << this->Pole[1] << ", " << this->Pole[2]
     << "\n";
  os << indent << "Prime: " << this->Prime[0] << ", " << this->Prime[1] << ", " << this->Prime[2]
     << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeSphericalTexture(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXSphericalTextureEffect>::New();
  if (const std::string* file = p.Find("map"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect spherical-texture:map"));
  }
  effect->SetFilter(
    ChoiceOf(p, "filter", vtkFXSphericalTextureEffect::GetFilterAsString(effect->GetFilter())) ==
        "linear"
      ? vtkFXSphericalTextureEffect::Linear
      : vtkFXSphericalTextureEffect::Mipmap);
  if (p.Has("center"))
  {
    effect->SetCenter(VectorOf(p, "center", effect->GetCenter()).data());
  }
  const std::array<double, 3> pole = VectorOf(p, "pole", effect->GetPole());
  const std::array<double, 3> prime = VectorOf(p, "prime", effect->GetPrime());
  for (const char* key : { "pole", "prime" })
  {
    const std::array<double, 3>& v = key[1] == 'o' ? pole : prime;
    if (v[0] == 0 && v[1] == 0 && v[2] == 0)
    {
      throw UsageError(std::string("--effect spherical-texture:") + key + ": " + *p.Find(key) +
        " is not a direction");
    }
  }
  effect->SetPole(pole.data());
  effect->SetPrime(prime.data());
  return effect;
}
}

Description SphericalTextureDescription()
{
  return { "spherical-texture",
    "textured spheres (book chapters 16 and 17): an equirectangular map read per pixel by the "
    "direction from the centre, no seam, no pinch, as the lit diffuse colour",
    { File("map", "none",
        "the equirectangular image (PNG, JPEG, EXR, TIFF): longitude across, "
        "latitude up"),
      Choice("filter", "mipmap",
        "through mipmaps (seamless at the date line) or bilinear from "
        "the full image",
        { "mipmap", "linear" }),
      Numbers("center", "the mesh's centre",
        "the centre directions are taken from (data "
        "coordinates)",
        3, -1e30, 1e30)
        .Writes("X,Y,Z"),
      Numbers("pole", "0,0,1", "the north pole's direction (data coordinates)", 3, -1e30, 1e30)
        .Writes("X,Y,Z"),
      Numbers("prime", "1,0,0", "the direction of longitude 0 (data coordinates)", 3, -1e30, 1e30)
        .Writes("X,Y,Z") },
    MakeSphericalTexture,
    { "--source", "textured-sphere", "--effect",
      "spherical-texture:map={data}/planet_map.png,center=0,0,0" } };
}
}
