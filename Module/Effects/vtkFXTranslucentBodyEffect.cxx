#include "vtkFXTranslucentBodyEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                      // its property
#include "vtkCamera.h"                     // parallel projection
#include "vtkFXLightModel.h"               // every light
#include "vtkFXTranslucentBodyFunctions.h" // GLSL: distances, crossings, opacity
#include "vtkObjectFactory.h"              // for vtkStandardNewMacro
#include "vtkOpenGLRenderWindow.h"         // the viewport drawn
#include "vtkOpenGLState.h"                // ... from the state
#include "vtkProperty.h"                   // lighting
#include "vtkRenderer.h"                   // camera, window
#include "vtkShaderProgram.h"              // the stack's measuring flag
#include "vtkTextureObject.h"              // the measurement's texture unit
#include "vtkfxOpenGL.h"                   // GL_VIEWPORT

vtkStandardNewMacro(vtkFXTranslucentBodyEffect);

namespace
{
enum Uniform
{
  MeasuredUniform,
  MeasurementUniform,
  OriginUniform,
  ParallelUniform,
  SigmaUniform,
  WaxinessUniform,
  TranslucentUniform
};
const char* const ModeNames[] = { "book", "depth", "exact" };
}

//------------------------------------------------------------------------------
vtkFXTranslucentBodyEffect::vtkFXTranslucentBodyEffect()
{
  this->Uniforms.SetSuffixes(
    { "measured", "measurement", "origin", "parallel", "sigma", "waxiness", "translucent" });
}

vtkFXTranslucentBodyEffect::~vtkFXTranslucentBodyEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXTranslucentBodyEffect::GetModeAsString(int mode)
{
  return mode >= Book && mode <= Exact ? ModeNames[mode] : "unknown";
}

//------------------------------------------------------------------------------
void vtkFXTranslucentBodyEffect::SetTranslucentColor(double r, double g, double b)
{
  this->SetColorParameter("TranslucentColor", this->TranslucentColor, r, g, b);
}

//------------------------------------------------------------------------------
int vtkFXTranslucentBodyEffect::GetPathMeasurement() const
{
  return this->Mode == Book ? SummedBacklight : this->Mode == Depth ? TwoDepths : EveryCrossing;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentBodyEffect::BeginMeasurement(vtkActor* actor)
{
  this->Measuring = actor;
}

void vtkFXTranslucentBodyEffect::EndMeasurement()
{
  this->Measuring = nullptr;
}

void vtkFXTranslucentBodyEffect::SetMeasurement(vtkActor* actor, vtkTextureObject* measurement)
{
  if (measurement)
  {
    this->Measurements[actor] = measurement;
  }
  else
  {
    this->Measurements.erase(actor);
  }
}

//------------------------------------------------------------------------------
void vtkFXTranslucentBodyEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  const bool lit = vtkFXLightModel::IsLit(context);
  const std::string mode = std::to_string(this->Mode);
  code.RequireSeenNormal = true; // the side (entry or exit), N and V
  code.AddFunction("vtkfxBodyDistance", vtkFXTranslucentBodyFunctions);
  // the stack declares vtkfxMeasuring (1 while vtkFXBodyThicknessPass
  // measures the body), vtkfxPathKept and vtkfxPathCut (what a cutaway keeps)
  code.FragmentDeclarations += "uniform int " + p + "measured;\nuniform sampler2D " + p +
    "measurement;\nuniform vec2 " + p + "origin;\nuniform int " + p + "parallel;\nuniform float " +
    p + "sigma;\nuniform float " + p + "waxiness;\nuniform vec3 " + p + "translucent;\n";

  std::string post = "  { // translucent body\n    float d = vtkfxBodyDistance(" +
    context.PositionVC + ", " + p + "parallel);\n";

  // 1. measuring: this fragment's crossing (or the book's backlight through
  // a back face), then nothing else. Distances count only what effects keep
  // of the ray (a cutaway's cut is no path), and a fragment they remove is
  // a crossing that is not drawn.
  post += "    if (vtkfxMeasuring != 0)\n    {\n      d *= 1.0 - vtkfxPathCut;\n";
  if (this->Mode == Book)
  {
    post += "      vec3 b = vec3(0.0);\n";
    if (lit)
    {
      post += "      if (!vtkfxFront && vtkfxPathKept)\n      { // lit from behind, through its "
              "outward normal\n"
              "        vec3 outward = -vtkfxNSeen;\n" +
        vtkFXLightModel::ForEachLight(context, code, "outward", context.PositionVC,
          "        b += a * C * max(0.0, dot(outward, L));\n") +
        "        b *= " + p + "translucent * (1.0 - abs(dot(vtkfxNSeen, vtkfxV)));\n      }\n";
    }
    post += "      gl_FragData[0] = vec4(b, 0.0);\n";
  }
  else
  {
    post += "      gl_FragData[0] = vtkfxBodyCrossing(" + mode + ", vtkfxFront, d);\n";
  }
  // the fragments counted, front + 1024 back, for the opacity split below
  post +=
    "      float seen = vtkfxFront || vtkfxPathEntry ? 1.0 : 1024.0; // a cap counts as front\n"
    "      gl_FragData[1] = vec4(vtkfxPathKept ? seen : 0.0, 0.0, 0.0, 0.0);\n"
    "      return;\n    }\n";

  // 2. drawing: the waxy diffuse term
  if (lit)
  {
    post += "    {\n      vec3 wax = vec3(0.0);\n" +
      vtkFXLightModel::ForEachLight(context, code, "vtkfxNSeen", context.PositionVC,
        "      wax += a * C * (1.0 - max(0.0, dot(vtkfxNSeen, L)));\n") +
      "      gl_FragData[0].rgb += " + p + "waxiness * wax * diffuseColor;\n    }\n";
  }
  // 3. drawing, measured: the book's backlight on the front faces; or the
  // opacity 1 - exp(-sigma t) shared by the body's front fragments on the
  // pixel, and a cutaway's caps (its back fragments where none is in front:
  // the camera inside),
  // each 1 - exp(-sigma t / n), so that together they let exp(-sigma t) through
  post += "    if (" + p + "measured != 0)\n    {\n      vec4 m = texelFetch(" + p +
    "measurement, ivec2(gl_FragCoord.xy - " + p + "origin), 0);\n";
  if (this->Mode == Book)
  {
    post += "      if (!vtkfxFront)\n      {\n        discard; // the book draws the front only\n"
            "      }\n"
            "      gl_FragData[0].rgb += m.rgb * (1.0 - abs(dot(vtkfxNSeen, vtkfxV)));\n";
  }
  else
  {
    post += "      float n = vtkfxFront || vtkfxPathEntry ? m.g : (m.g > 0.5 ? 0.0 : m.b);\n"
            "      if (n < 0.5)\n      {\n        discard;\n      }\n"
            "      gl_FragData[0].a = vtkfxBodyOpacity(" +
      p + "sigma, m.r / n);\n";
  }
  post += "    }\n  }\n";
  code.FragmentPostLight += post;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentBodyEffect::SetUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor)
{
  this->Uniforms.Bind(program, prefix);
  if (program->IsUniformUsed("vtkfxMeasuring"))
  {
    program->SetUniformi("vtkfxMeasuring", actor && actor == this->Measuring ? 1 : 0);
  }
  this->Uniforms.Set(SigmaUniform, this->Sigma);
  this->Uniforms.Set(WaxinessUniform, this->Waxiness);
  this->Uniforms.Set3(TranslucentUniform, this->TranslucentColor);
}

//------------------------------------------------------------------------------
void vtkFXTranslucentBodyEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  this->Uniforms.Bind(program, prefix);
  this->Uniforms.Set(ParallelUniform, renderer->GetActiveCamera()->GetParallelProjection() ? 1 : 0);
  if (actor && actor == this->Measuring)
  {
    this->Uniforms.Set(MeasuredUniform, 0);
    return;
  }
  auto found = this->Measurements.find(actor);
  vtkTextureObject* measurement = found == this->Measurements.end() ? nullptr : found->second;
  this->Uniforms.Set(MeasuredUniform, measurement ? 1 : 0);
  if (!measurement)
  {
    if (this->ReportedRenderers.insert(renderer).second)
    {
      vtkErrorMacro(<< "translucent-body on " << (actor ? actor->GetClassName() : "a prop") << " ("
                    << actor << "), mode " << GetModeAsString(this->Mode)
                    << ": no vtkFXBodyThicknessPass measured the body in this frame, so it is "
                       "drawn with its own opacity; install one as the translucent step of the "
                       "renderer's vtkRenderStepsPass, and make the actor translucent (opacity "
                       "below 1, or ForceTranslucentOn) so that VTK draws it in that step");
    }
    return;
  }
  // the measurement covers the renderer's area; the viewport is that area in
  // whatever framebuffer is drawn (the window's, a translucent pass's own)
  GLint viewport[4] = { 0, 0, 0, 0 };
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  this->Uniforms.Set2(OriginUniform, viewport[0], viewport[1]);
  this->Uniforms.Set(MeasurementUniform, measurement->GetTextureUnit());
}

//------------------------------------------------------------------------------
std::string vtkFXTranslucentBodyEffect::PrepareActor(vtkActor* actor)
{
  if (!actor)
  {
    return "no actor";
  }
  vtkProperty* property = actor->GetProperty();
  if (property->GetBackfaceCulling() || property->GetFrontfaceCulling())
  {
    return std::string("the body's thickness needs both faces, not ") +
      (property->GetBackfaceCulling() ? "back" : "front") + "-face culling";
  }
  actor->ForceTranslucentOn(); // measured and drawn in the translucent step
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkFXTranslucentBodyEffect::IsIdle(vtkActor* actor)
{
  return this->Mode == Book && actor && !actor->GetProperty()->GetLighting();
}

//------------------------------------------------------------------------------
void vtkFXTranslucentBodyEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "Waxiness: " << this->Waxiness << "\n";
  os << indent << "TranslucentColor: " << this->TranslucentColor[0] << ", "
     << this->TranslucentColor[1] << ", " << this->TranslucentColor[2] << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeTranslucentBody(const NamedParameters& p, vtkProperty*)
{
  auto body = vtkSmartPointer<vtkFXTranslucentBodyEffect>::New();
  const std::string mode =
    ChoiceOf(p, "mode", vtkFXTranslucentBodyEffect::GetModeAsString(body->GetMode()));
  body->SetMode(mode == "book" ? vtkFXTranslucentBodyEffect::Book
      : mode == "depth"        ? vtkFXTranslucentBodyEffect::Depth
                               : vtkFXTranslucentBodyEffect::Exact);
  body->SetSigma(NumberOf(p, "sigma", body->GetSigma()));
  body->SetWaxiness(NumberOf(p, "waxiness", body->GetWaxiness()));
  body->SetTranslucentColor(VectorOf(p, "translucent", body->GetTranslucentColor()).data());
  return body;
}
}

Description TranslucentBodyDescription()
{
  return { "translucent-body",
    "translucent bodies (book chapter 34): the book's waxiness and backlight, or the opacity "
    "1 - exp(-sigma t) of the path length t through the body along each pixel's ray",
    { Choice("mode", "exact",
        "book: the book's fakes; depth: nearest entry to farthest exit; exact: every "
        "entry/exit pair",
        { "book", "depth", "exact" }),
      Number(
        "sigma", "1", "the extinction coefficient per world unit (depth, exact)", 0.0, 1e30, 10),
      Number("waxiness", "0", "the diffuse term w + (1 - w) max(0, N.L)", 0.0, 1.0, 1),
      Color("translucent", "1,0.8,0.6", "book: the backlight's colour R,G,B") },
    MakeTranslucentBody };
}
}
