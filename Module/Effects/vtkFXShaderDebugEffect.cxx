#include "vtkFXShaderDebugEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                  // its bounds and mapper
#include "vtkCamera.h"                 // the view transform
#include "vtkDataArray.h"              // the texture coordinates
#include "vtkDataObject.h"             // FIELD_ASSOCIATION_POINTS
#include "vtkFXEffectTexture.h"        // MapTextureCoordinates
#include "vtkFXShaderDebugFunctions.h" // GLSL: vtkfxDebugDirection
#include "vtkMatrix4x4.h"              // the uniforms
#include "vtkNew.h"                    // matrices
#include "vtkObjectFactory.h"          // for vtkStandardNewMacro
#include "vtkPointData.h"              // the texture coordinates
#include "vtkPolyData.h"               // the mesh
#include "vtkPolyDataMapper.h"         // the drawn mesh
#include "vtkRenderer.h"               // the camera
#include "vtkSmartPointer.h"           // the copy

#include <array> // the names

vtkStandardNewMacro(vtkFXShaderDebugEffect);

namespace
{
enum Uniform
{
  FromViewUniform, ///< mat4: view to world for directions (normals: its transpose's inverse)
  ToColourUniform  ///< mat4: view position to the colour over the bounds
};

const std::array<const char*, 6> Names = { "normal", "position", "view", "texcoord", "depth",
  "side" };

// The mesh the actor's mapper draws, or null.
vtkPolyData* DrawnMesh(vtkActor* actor)
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor ? actor->GetMapper() : nullptr);
  return mapper ? mapper->GetInput() : nullptr;
}
}

//------------------------------------------------------------------------------
vtkFXShaderDebugEffect::vtkFXShaderDebugEffect()
{
  this->Uniforms.SetSuffixes({ "fromView", "toColour" });
}

vtkFXShaderDebugEffect::~vtkFXShaderDebugEffect() = default;

//------------------------------------------------------------------------------
const char* vtkFXShaderDebugEffect::GetShowAsString(int show)
{
  return show >= Normal && show <= Side ? Names[show] : "normal";
}

//------------------------------------------------------------------------------
void vtkFXShaderDebugEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  const std::string& p = context.Prefix;
  std::string colour;
  switch (this->Show)
  {
    case Position:
      // (x - min) / (max - min) of the world position, one matrix from the view position
      code.RequireView = true; // Context::PositionVC
      code.FragmentDeclarations += "uniform mat4 " + p + "toColour;\n";
      colour = "(" + p + "toColour * vec4(" + context.PositionVC + ", 1.0)).xyz";
      break;
    case View:
      code.RequireView = true;
      code.AddFunction("vtkfxDebug", vtkFXShaderDebugFunctions);
      code.FragmentDeclarations += "uniform mat4 " + p + "fromView;\n";
      colour = "vtkfxDebugDirection(" + p + "fromView, vtkfxV, vtkfxHasV)";
      break;
    case TextureCoordinates:
    {
      // the attribute PrepareActor maps; declared once however many effects read it
      const std::string attribute = GetTextureCoordinatesAttribute();
      code.VertexDeclarations +=
        "#ifndef VTKFX_DEBUG_TCOORD\n#define VTKFX_DEBUG_TCOORD\nin vec2 " + attribute +
        ";\n#endif\n";
      code.AddVarying("vec2", p + "tcoord");
      code.VertexImpl += "  " + p + "tcoordVSOutput = " + attribute + "; // shader-debug\n";
      colour = "vec3(" + p + "tcoordVSOutput, 0.0)";
      break;
    }
    case Depth:
      colour = "vec3(gl_FragCoord.z)";
      break;
    case Side:
      code.RequireSide = true;
      colour = "vtkfxFront ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)";
      break;
    default: // Normal
    {
      code.RequireNormal = true;
      code.AddFunction("vtkfxDebug", vtkFXShaderDebugFunctions);
      code.FragmentDeclarations += "uniform mat4 " + p + "fromView;\n";
      // the normal as the mesh gives it, on both sides of a face
      std::string outward = "vtkfxN";
      if (!context.PointNormals)
      {
        code.RequireSide = true; // the face normal faces the viewer: the winding's on the front
        outward = "(vtkfxFront ? vtkfxN : -vtkfxN)";
      }
      else if (context.NormalFlippedOnBackFaces)
      {
        outward = "(gl_FrontFacing ? vtkfxN : -vtkfxN)"; // VTK 9.1's flip undone
      }
      colour = "vtkfxDebugDirection(" + p + "fromView, " + outward + ", vtkfxHasN)";
      break;
    }
  }
  code.FragmentFinal +=
    "  gl_FragData[0].rgb = " + colour + "; // shader-debug: " + GetShowAsString(this->Show) + "\n";
}

//------------------------------------------------------------------------------
void vtkFXShaderDebugEffect::SetUniforms(vtkShaderProgram*, const std::string&, vtkActor* actor)
{
  if (this->Show != TextureCoordinates || this->ReportedMissingCoordinates)
  {
    return;
  }
  vtkPolyData* mesh = DrawnMesh(actor);
  if (!mesh || !mesh->GetPointData()->GetTCoords())
  {
    this->ReportedMissingCoordinates = true;
    vtkErrorMacro(<< "shader-debug: show=texcoord: the actor's mesh has no point texture "
                     "coordinates; drawn black");
  }
}

//------------------------------------------------------------------------------
void vtkFXShaderDebugEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer)
{
  if (this->Show != Normal && this->Show != View && this->Show != Position)
  {
    return;
  }
  this->Uniforms.Bind(program, prefix);
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  vtkNew<vtkMatrix4x4> worldFromView;
  vtkMatrix4x4::Invert(view, worldFromView);
  if (this->Show == Position)
  {
    // (x - min) / (max - min) of the world position, from the view position
    const double* bounds = actor->GetBounds();
    vtkNew<vtkMatrix4x4> toColour;
    for (int k = 0; k < 3; ++k)
    {
      const double extent = bounds[2 * k + 1] - bounds[2 * k];
      const double scale = extent > 0.0 ? 1.0 / extent : 0.0;
      for (int c = 0; c < 4; ++c)
      {
        toColour->SetElement(k, c, scale * worldFromView->GetElement(k, c));
      }
      toColour->SetElement(
        k, 3, toColour->GetElement(k, 3) - (extent > 0.0 ? bounds[2 * k] * scale : -0.5));
    }
    this->Uniforms.SetMatrix(ToColourUniform, toColour);
    return;
  }
  if (this->Show == Normal)
  {
    // normals turn by the inverse transpose of the directions' turn: V's transpose
    vtkNew<vtkMatrix4x4> transposed;
    vtkMatrix4x4::Transpose(view, transposed);
    this->Uniforms.SetMatrix(FromViewUniform, transposed);
    return;
  }
  this->Uniforms.SetMatrix(FromViewUniform, worldFromView);
}

//------------------------------------------------------------------------------
std::string vtkFXShaderDebugEffect::PrepareActor(vtkActor* actor)
{
  if (this->Show != TextureCoordinates)
  {
    return std::string();
  }
  const std::string why = vtkfx::MapTextureCoordinates(
    actor, GetTextureCoordinatesArray(), GetTextureCoordinatesAttribute());
  return why.empty() ? why : "show=texcoord: " + why;
}

//------------------------------------------------------------------------------
void vtkFXShaderDebugEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Show: " << GetShowAsString(this->Show) << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
vtkSmartPointer<vtkFXEffect> MakeShaderDebug(const NamedParameters& p, vtkProperty*)
{
  auto debug = vtkSmartPointer<vtkFXShaderDebugEffect>::New();
  const std::string show =
    ChoiceOf(p, "show", vtkFXShaderDebugEffect::GetShowAsString(debug->GetShow()));
  for (int k = vtkFXShaderDebugEffect::Normal; k <= vtkFXShaderDebugEffect::Side; ++k)
  {
    if (show == vtkFXShaderDebugEffect::GetShowAsString(k))
    {
      debug->SetShow(k);
    }
  }
  return debug;
}
}

Description ShaderDebugDescription()
{
  return { "shader-debug",
    "shader debugging (book chapter 4): one quantity as a colour, unlit: the world normal "
    "(N + 1) / 2, the position over the bounds, the direction to the eye, (u, v, 0), the "
    "window depth, or the side (front green, back red)",
    { Choice("show", "normal", "the quantity drawn",
      { "normal", "position", "view", "texcoord", "depth", "side" }) },
    MakeShaderDebug };
}
}
