#include "vtkFXSphereImpostorMapper.h"

#include "vtkActor.h"                         // its matrix and property
#include "vtkDoubleArray.h"                   // positions, cleaned
#include "vtkFXEffect.h"                      // shadows received
#include "vtkFXSphereImpostorFunctions.h"     // GLSL: the ray against the sphere
#include "vtkFXSphereImpostorGS.h"            // GLSL: the quads
#include "vtkFXSphereImpostorVS.h"            // GLSL: the centres
#include "vtkFloatArray.h"                    // the radii
#include "vtkMath.h"                          // determinant
#include "vtkMatrix3x3.h"                     // ... of the actor's linear part
#include "vtkMatrix4x4.h"                     // the actor's matrix
#include "vtkObjectFactory.h"                 // for vtkStandardNewMacro
#include "vtkOpenGLCamera.h"                  // the projection
#include "vtkOpenGLHelper.h"                  // the primitive drawn
#include "vtkOpenGLIndexBufferObject.h"       // its count
#include "vtkOpenGLVertexBufferObject.h"      // shift and scale
#include "vtkOpenGLVertexBufferObjectGroup.h" // the attributes
#include "vtkPointData.h"                     // the radius array
#include "vtkPolyData.h"                      // the input
#include "vtkProperty.h"                      // opacity
#include "vtkRenderer.h"                      // the camera
#include "vtkShaderProgram.h"                 // uniforms, substitutions
#include "vtkTransform.h"                     // the VBO's inverse shift and scale
#include "vtkUnsignedCharArray.h"             // colours
#include "vtkfxOpenGL.h"                      // glDrawArrays, depth clamp

#include <algorithm> // std::min, std::max, std::copy
#include <cmath>     // std::isfinite, std::cbrt
#include <regex>     // the lights' colours in VTK's code

vtkStandardNewMacro(vtkFXSphereImpostorMapper);

//------------------------------------------------------------------------------
vtkFXSphereImpostorMapper::vtkFXSphereImpostorMapper() = default;
vtkFXSphereImpostorMapper::~vtkFXSphereImpostorMapper() = default;

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::SetRadiusArrayName(const std::string& name)
{
  if (name != this->RadiusArrayName)
  {
    this->RadiusArrayName = name;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::ComputeRadii(vtkPolyData* input)
{
  // once per change of the input or the parameters, not on every GetBounds
  if (input && input == this->RadiiInput && this->RadiiTime > input->GetMTime() &&
    this->RadiiTime > this->GetMTime())
  {
    return;
  }
  this->RadiiInput = input;
  this->RadiiTime.Modified();
  const vtkIdType n = input && input->GetPoints() ? input->GetNumberOfPoints() : 0;
  vtkDataArray* values = nullptr;
  if (n > 0 && !this->RadiusArrayName.empty())
  {
    values = input->GetPointData()->GetArray(this->RadiusArrayName.c_str());
    if (!values && this->ReportedMissing != this->RadiusArrayName)
    {
      vtkErrorMacro(<< "sphere impostors: the input has no point array \"" << this->RadiusArrayName
                    << "\" for the radii; every sphere has Radius " << this->Radius);
      this->ReportedMissing = this->RadiusArrayName;
    }
  }
  this->Radii->SetNumberOfComponents(1);
  this->Radii->SetNumberOfTuples(n);
  this->NumberOfSpheres = 0;
  double b[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    double r = values ? this->RadiusScale * values->GetComponent(i, 0) : this->Radius;
    if (!(r > 0.0) || !std::isfinite(r) || r > 1e30 || !std::isfinite(p[0]) ||
      !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      r = 0.0; // no sphere
    }
    this->NumberOfSpheres += r > 0.0 ? 1 : 0;
    this->Radii->SetValue(i, static_cast<float>(r));
    for (int k = 0; r > 0.0 && k < 3; ++k)
    {
      b[2 * k] = std::min(b[2 * k], p[k] - r);
      b[2 * k + 1] = std::max(b[2 * k + 1], p[k] + r);
    }
  }
  this->Radii->Modified();
  if (b[0] <= b[1])
  {
    std::copy(b, b + 6, this->SphereBounds);
  }
  else
  {
    vtkMath::UninitializeBounds(this->SphereBounds);
  }
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::ComputeBounds()
{
  // the spheres' own: the points (VTK's mapper takes the cells' points, and
  // a point cloud may have no cells), each grown by its radius
  vtkMath::UninitializeBounds(this->Bounds);
  vtkPolyData* input = this->GetInput();
  if (!input || !input->GetPoints())
  {
    return;
  }
  this->ComputeRadii(input);
  std::copy(this->SphereBounds, this->SphereBounds + 6, this->Bounds);
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::GetShaderTemplate(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::GetShaderTemplate(shaders, ren, act); // VTK's fragment shader
  shaders[vtkShader::Vertex]->SetSource(vtkFXSphereImpostorVS);
  shaders[vtkShader::Geometry]->SetSource(vtkFXSphereImpostorGS);
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  // Before VTK's replacements, so that they find these tags taken (the
  // depth-peeling passes fill Depth::Impl only while it is there, and
  // gl_FragDepth is then this class's).
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Dec",
    std::string("in vec4 vertexVCVSOutput; // the quad's point, homogeneous\n"
                "in vec4 centerVCVSOutput; // the sphere: centre, radius\n"
                "uniform mat4 VCDCMatrix;\n") +
      vtkFXSphereImpostorFunctions);
  vtkShaderProgram::Substitute(fs, "//VTK::PositionVC::Impl",
    "vec4 vertexVC = vec4(vertexVCVSOutput.xyz / vertexVCVSOutput.w, 1.0);\n");
  vtkShaderProgram::Substitute(fs, "//VTK::Depth::Impl",
    "  // vtkFXSphereImpostorMapper: where this pixel's view ray meets the sphere\n"
    "  vec3 vtkfxImpostorN;\n"
    "  {\n"
    "    vec3 dir = cameraParallel == 1 ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);\n"
    "    vec3 eye = cameraParallel == 1 ? vec3(vertexVC.xy, 0.0) : vec3(0.0);\n"
    "    vec3 hit;\n"
    "    float depth;\n"
    "    if (!vtkfxSphereImpostorHit(eye, dir, centerVCVSOutput.xyz, centerVCVSOutput.w, "
    "VCDCMatrix, hit, vtkfxImpostorN, depth))\n"
    "    {\n"
    "      discard;\n"
    "    }\n"
    "    vertexVC = vec4(hit, 1.0);\n"
    "    gl_FragDepth = depth;\n"
    "  }\n");
  vtkShaderProgram::Substitute(
    fs, "//VTK::Normal::Impl", "  vec3 normalVCVSOutput = vtkfxImpostorN;\n");
  // what VTK would add for meshes: clipping planes, edges, coincident offsets
  for (const char* tag : { "//VTK::Clip::Dec", "//VTK::Clip::Impl", "//VTK::Edges::Dec",
         "//VTK::Edges::Impl", "//VTK::Coincident::Dec", "//VTK::Coincident::Impl" })
  {
    vtkShaderProgram::Substitute(fs, tag, "");
  }
  if (this->Shadows)
  {
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec",
      std::string("//VTK::Light::Dec\n") + this->Shadows->GetLightVisibilityCode(), false);
  }
  shaders[vtkShader::Fragment]->SetSource(fs);
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  if (this->Shadows)
  {
    // each of VTK's lights in its lighting code, however many (lightColor0 ... lightColorN,
    // whole names: lightColor1 is no part of lightColor10), times what the point sees of it
    fs = shaders[vtkShader::Fragment]->GetSource();
    const std::string visibility = this->Shadows->GetLightVisibilityFunction();
    const size_t main = fs.find("void main");
    std::string body = main == std::string::npos ? std::string() : fs.substr(main);
    static const std::regex lightColor("\\blightColor([0-9]+)\\b");
    body = std::regex_replace(body, lightColor, "(" + visibility + "($1, vertexVC.xyz) * $&)");
    if (main != std::string::npos)
    {
      fs = fs.substr(0, main) + body;
    }
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::SetShadows(vtkFXEffect* shadows)
{
  if (shadows && (!shadows->GetLightVisibilityFunction() || !shadows->GetLightVisibilityCode()))
  {
    vtkErrorMacro(<< "SetShadows: the effect " << shadows->GetEffectName()
                  << " shadows no lights (it has no light visibility function); the spheres "
                     "stay unshadowed");
    shadows = nullptr;
  }
  if (this->Shadows != shadows)
  {
    this->Shadows = shadows;
    this->Modified(); // another shader
  }
}

//------------------------------------------------------------------------------
vtkFXEffect* vtkFXSphereImpostorMapper::GetShadows() const
{
  return this->Shadows;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFXSphereImpostorMapper::UpdateSpheres()
{
  this->Update();
  vtkPolyData* input = this->GetInput();
  return std::max(this->GetMTime(), input ? input->GetMTime() : vtkMTimeType(0));
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::AppendWorldSpheres(vtkActor* actor, std::vector<double>& spheres)
{
  vtkPolyData* input = this->GetInput();
  if (!actor || !input || !input->GetPoints())
  {
    return;
  }
  vtkNew<vtkMatrix4x4> matrix;
  actor->GetMatrix(matrix);
  const double scale = std::cbrt(std::abs(matrix->Determinant()));
  vtkDataArray* radii = this->RadiusArrayName.empty()
    ? nullptr
    : input->GetPointData()->GetArray(this->RadiusArrayName.c_str());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[4] = { 0, 0, 0, 1 }, w[4];
    input->GetPoint(i, p);
    const double r = scale * (radii ? radii->GetComponent(i, 0) * this->RadiusScale : this->Radius);
    matrix->MultiplyPoint(p, w);
    if (r > 0.0 && vtkMath::IsFinite(r) && vtkMath::IsFinite(w[0]) && vtkMath::IsFinite(w[1]) &&
      vtkMath::IsFinite(w[2]))
    {
      spheres.insert(spheres.end(), { w[0], w[1], w[2], r });
    }
  }
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::SetCameraShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  auto* camera = static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera());
  vtkMatrix4x4* wcvc;
  vtkMatrix3x3* normals;
  vtkMatrix4x4* vcdc;
  vtkMatrix4x4* wcdc;
  camera->GetKeyMatrices(ren, wcvc, normals, vcdc, wcdc);
  program->SetUniformMatrix("VCDCMatrix", vcdc);
  // a sphere's radius in view units: the actor's linear part, as one scale
  double scale = 1.0;
  if (act && !act->GetIsIdentity())
  {
    vtkMatrix4x4* m = act->GetMatrix();
    const double linear[3][3] = { { m->GetElement(0, 0), m->GetElement(0, 1), m->GetElement(0, 2) },
      { m->GetElement(1, 0), m->GetElement(1, 1), m->GetElement(1, 2) },
      { m->GetElement(2, 0), m->GetElement(2, 1), m->GetElement(2, 2) } };
    scale = std::cbrt(std::abs(vtkMath::Determinant3x3(linear)));
    scale = std::isfinite(scale) ? scale : 0.0;
  }
  program->SetUniformf("vtkfxRadiusScale", static_cast<float>(scale));
  if (this->Shadows)
  {
    this->Shadows->SetRendererUniforms(program, std::string(), act, ren);
  }
}

//------------------------------------------------------------------------------
int vtkFXSphereImpostorMapper::CanUseTextureMapForColoring(vtkDataObject*)
{
  return 0;
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* input = this->CurrentInput;
  for (int i = PrimitiveStart; i < PrimitiveEnd; ++i)
  {
    this->Primitives[i].IBO->IndexCount = 0;
  }
  this->VBOBuildTime.Modified();
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    this->NumberOfSpheres = 0;
    return;
  }
  this->ComputeRadii(input);
  // colours from the scalars as VTK maps them (their own alpha; the
  // property's opacity multiplies it in the shader), or the property's
  vtkUnsignedCharArray* colors = this->ScalarVisibility ? this->MapScalars(1.0) : nullptr;
  // positions that are not finite (no sphere there) would spoil VTK's shift
  // and scale of all of them: a copy with those at the first good one
  vtkDataArray* positions = input->GetPoints()->GetData();
  if (this->NumberOfSpheres < input->GetNumberOfPoints())
  {
    this->Positions->DeepCopy(positions);
    double good[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      if (this->Radii->GetValue(i) > 0.0f)
      {
        input->GetPoint(i, good);
        break;
      }
    }
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      if (this->Radii->GetValue(i) == 0.0f)
      {
        this->Positions->SetTuple(i, good);
      }
    }
    positions = this->Positions;
  }
  this->VBOs->CacheDataArray("vertexMC", positions, ren, VTK_FLOAT);
  if (vtkOpenGLVertexBufferObject* vbo = this->VBOs->GetVBO("vertexMC"))
  {
    vbo->SetCoordShiftAndScaleMethod(
      static_cast<vtkOpenGLVertexBufferObject::ShiftScaleMethod>(this->ShiftScaleMethod));
    vbo->SetProp3D(act);
    vbo->SetCamera(ren->GetActiveCamera());
  }
  this->VBOs->CacheDataArray("radiusMC", this->Radii, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("scalarColor",
    colors && colors->GetNumberOfComponents() == 4 ? colors : nullptr, ren, VTK_UNSIGNED_CHAR);
  this->VBOs->BuildAllVBOs(ren);
  // far or large coordinates: VTK's shift and scale of the positions, undone
  // by the model-to-view matrix VTK's camera uniforms carry
  vtkOpenGLVertexBufferObject* vbo = this->VBOs->GetVBO("vertexMC");
  if (vbo && vbo->GetCoordShiftAndScaleEnabled())
  {
    const std::vector<double>& shift = vbo->GetShift();
    const std::vector<double>& scale = vbo->GetScale();
    this->VBOInverseTransform->Identity();
    this->VBOInverseTransform->Translate(shift[0], shift[1], shift[2]);
    this->VBOInverseTransform->Scale(1.0 / scale[0], 1.0 / scale[1], 1.0 / scale[2]);
    this->VBOInverseTransform->GetTranspose(this->VBOShiftScale);
  }
  // one vertex per point; the count lets VTK bind the attributes
  this->Primitives[PrimitiveTris].IBO->IndexCount = input->GetNumberOfPoints();
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
  vtkOpenGLHelper& helper = this->Primitives[PrimitiveTris];
  const auto count = static_cast<GLsizei>(helper.IBO->IndexCount);
  if (count == 0)
  {
    return;
  }
  this->UpdateShaders(helper, ren, act);
  if (!helper.Program)
  {
    return; // the shader cache reported why
  }
  // the quads unclipped by the near and far planes: each pixel's crossing is
  const GLboolean clamped = glIsEnabled(GL_DEPTH_CLAMP);
  glEnable(GL_DEPTH_CLAMP);
  glDrawArrays(GL_POINTS, 0, count);
  if (!clamped)
  {
    glDisable(GL_DEPTH_CLAMP);
  }
}

//------------------------------------------------------------------------------
void vtkFXSphereImpostorMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent
     << "RadiusArrayName: " << (this->RadiusArrayName.empty() ? "(none)" : this->RadiusArrayName)
     << "\n";
  os << indent << "RadiusScale: " << this->RadiusScale << "\n";
  os << indent << "NumberOfSpheres: " << this->NumberOfSpheres << "\n";
  os << indent << "Shadows: " << (this->Shadows ? this->Shadows->GetEffectName() : "(none)")
     << "\n";
}
