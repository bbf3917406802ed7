#include "vtkFXParallaxEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"               // a prop, for the stack
#include "vtkFXEffectStack.h"       // the effects that read the coordinates
#include "vtkFXImageReader.h"       // height=FILE
#include "vtkFXParallaxFunctions.h" // GLSL: vtkfxParallaxGradients, vtkfxParallax
#include "vtkImageData.h"           // the map
#include "vtkObjectFactory.h"       // for vtkStandardNewMacro
#include "vtkTextureObject.h"       // the wrap modes

vtkStandardNewMacro(vtkFXParallaxEffect);

namespace
{
enum Uniform
{
  HeightUniform,
  ScaleUniform,
  StepsUniform,
  RefineUniform,
  MaxOffsetUniform
};
}

//------------------------------------------------------------------------------
vtkFXParallaxEffect::vtkFXParallaxEffect()
{
  this->Uniforms.SetSuffixes({ "height", "scale", "steps", "refine", "maxOffset" });
  this->Filter = Linear; // read in loops: the full image
}

vtkFXParallaxEffect::~vtkFXParallaxEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXParallaxEffect::GetMethodAsString(int method)
{
  return method == Book ? "book" : method == Steep ? "steep" : "relief";
}

//------------------------------------------------------------------------------
void vtkFXParallaxEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  AddTextureCoordinates(code, p);
  code.AddFunction("vtkfxParallax", vtkFXParallaxFunctions);
  code.RequireView = true; // the position
  code.FragmentDeclarations += "uniform sampler2D " + p + "height;\nuniform float " + p +
    "scale;\nuniform int " + p + "steps;\nuniform int " + p + "refine;\nuniform float " + p +
    "maxOffset;\n";
  const std::string& P = context.PositionVC;
  // early: before every effect's lookups (and alpha-cutout's discard, composed after this)
  code.FragmentEarly +=
    "  { // parallax (book chapter 22): the coordinates where the view ray meets the heights\n"
    "    vec3 dp1 = dFdx(" +
    P + "), dp2 = dFdy(" + P +
    ");\n"
    "    vec2 duv1 = dFdx(vtkfxTCoord), duv2 = dFdy(vtkfxTCoord);\n"
    "    vec3 gu, gv, n = cross(dp1, dp2);\n"
    "    vec3 V = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : -" +
    P +
    ";\n"
    "    if (vtkfxParallaxGradients(dp1, dp2, duv1, duv2, gu, gv) && vtkfxSafeNormalize(n) &&\n"
    "      vtkfxSafeNormalize(V))\n    {\n"
    "      n = dot(n, V) < 0.0 ? -n : n;\n"
    "      vtkfxTCoord = vtkfxParallax(" +
    p + "height, vtkfxTCoord, V, n, gu, gv, " + p + "scale, " + std::to_string(this->Method) +
    ", " + p + "steps, " + p + "refine, " + p + "maxOffset);\n    }\n  }\n";
}

//------------------------------------------------------------------------------
void vtkFXParallaxEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor*)
{
  vtkFXUniforms& u = this->Uniforms;
  u.Bind(program, prefix);
  u.Set(ScaleUniform, this->Scale);
  u.Set(StepsUniform, this->NumberOfSteps);
  u.Set(RefineUniform, this->NumberOfRefinements);
  u.Set(MaxOffsetUniform, this->MaxOffset);
}

void vtkFXParallaxEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  // repeating both ways, as vtkTexture does; bilinear (Filter Linear from the constructor)
  this->BindImage(
    actor, renderer, vtkTextureObject::Repeat, vtkTextureObject::Repeat, HeightUniform);
}

//------------------------------------------------------------------------------
std::string vtkFXParallaxEffect::PrepareActor(vtkActor* actor)
{
  return this->MapTextureCoordinates(actor);
}

//------------------------------------------------------------------------------
bool vtkFXParallaxEffect::IsIdle(vtkActor* actor)
{
  return !this->GetIdleReason(actor).empty();
}

std::string vtkFXParallaxEffect::GetIdleReason(vtkActor* actor)
{
  std::string reason = this->Superclass::GetIdleReason(actor);
  if (!reason.empty() || !actor)
  {
    return reason;
  }
  vtkFXEffectStack* stack = vtkFXEffectStack::Find(actor);
  for (int i = 0; stack && i < stack->GetNumberOfEffects(); ++i)
  {
    auto* reader = vtkFXTextureEffect::SafeDownCast(stack->GetEffect(i));
    if (reader && reader->ReadsTextureCoordinates() && !reader->IsIdle(actor))
    {
      return std::string();
    }
  }
  return "no effect of the actor reads the texture coordinates it moves (add glossy-texture, "
         "normal-map, texture-layers or alpha-cutout; VTK's own texture reads them unmoved)";
}

//------------------------------------------------------------------------------
void vtkFXParallaxEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Method: " << GetMethodAsString(this->Method) << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "NumberOfRefinements: " << this->NumberOfRefinements << "\n";
  os << indent << "MaxOffset: " << this->MaxOffset << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeParallax(const NamedParameters& p, vtkProperty*)
{
  auto effect = vtkSmartPointer<vtkFXParallaxEffect>::New();
  if (const std::string* file = p.Find("height"))
  {
    effect->SetImage(ReadImageParameter(*file, "--effect parallax:height"));
  }
  effect->SetScale(NumberOf(p, "scale", effect->GetScale()));
  const std::string method =
    ChoiceOf(p, "method", vtkFXParallaxEffect::GetMethodAsString(effect->GetMethod()));
  effect->SetMethod(method == "book" ? vtkFXParallaxEffect::Book
      : method == "steep"            ? vtkFXParallaxEffect::Steep
                                     : vtkFXParallaxEffect::Relief);
  effect->SetNumberOfSteps(static_cast<int>(NumberOf(p, "steps", effect->GetNumberOfSteps())));
  effect->SetNumberOfRefinements(
    static_cast<int>(NumberOf(p, "refine", effect->GetNumberOfRefinements())));
  effect->SetMaxOffset(NumberOf(p, "max-offset", effect->GetMaxOffset()));
  return effect;
}
}

Description ParallaxDescription()
{
  return { "parallax",
    "parallax mapping (book chapter 22): the texture effects' coordinates moved to where the "
    "view ray meets a height field",
    { File("height", "none", "the height map (PNG, JPEG, EXR, TIFF; its first channel)"),
      Number("scale", "0.05", "the heights' range in world units (-S/2 to +S/2)", 0.0, 1e6, 0.2),
      Choice("method", "relief",
        "the book's one step, steep parallax's layers, or relief mapping's layers and bisections",
        { "book", "steep", "relief" }),
      Integer("steps", "16", "steep and relief: the layers", 1, 256, 64),
      Integer("refine", "5", "relief: the bisections", 0, 32, 16),
      Number("max-offset", "0.05", "book: the largest offset of each coordinate", 0.0, 1.0, 0.2) },
    MakeParallax,
    { "--source", "plane", "--camera-position", "0,-1.1,0.9", "--view-up", "0,0,1", "--light",
      "directional:dir=-0.6,0.5,-0.6", "--effect",
      "parallax:height={data}/cobbles_height.png,scale=0.06", "--effect",
      "glossy-texture:map={data}/cobbles_height.png", "--effect",
      "normal-map:map={data}/cobbles_normal.png" } };
}
}
