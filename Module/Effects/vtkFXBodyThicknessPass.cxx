#include "vtkFXBodyThicknessPass.h"

#include "vtkActor.h"                    // the bodies
#include "vtkCamera.h"                   // the projection to undo
#include "vtkFXBodyThicknessResolveFS.h" // GLSL: the resolve
#include "vtkFXEffect.h"                 // what a body is, what a cut keeps
#include "vtkFXEffectStack.h"            // the bodies' effects
#include "vtkFXPolyDataMapper.h"         // ... on a vtkfx mapper too
#include "vtkFXRenderTarget.h"           // the area, float textures
#include "vtkFXTranslucentTargets.h"     // the measuring targets
#include "vtkInformation.h"              // the depth mask key
#include "vtkMatrix4x4.h"                // the projection
#include "vtkObjectFactory.h"            // for vtkStandardNewMacro
#include "vtkOpenGLActor.h"              // GLDepthMaskOverride
#include "vtkOpenGLFramebufferObject.h"  // the resolve's target
#include "vtkOpenGLQuadHelper.h"         // the resolve's quad
#include "vtkOpenGLRenderWindow.h"       // state, shader cache
#include "vtkOpenGLShaderCache.h"        // ReadyShaderProgram
#include "vtkOpenGLState.h"              // scoped savers
#include "vtkRenderState.h"              // props, renderer
#include "vtkRenderer.h"                 // camera, window
#include "vtkShaderProgram.h"            // uniforms
#include "vtkTextureObject.h"            // the measurements
#include "vtkfxOpenGL.h"                 // GL enums

#include <algorithm> // std::min, std::max
#include <cmath>     // std::floor, std::ceil

vtkStandardNewMacro(vtkFXBodyThicknessPass);

//------------------------------------------------------------------------------
vtkFXBodyThicknessPass::vtkFXBodyThicknessPass()
  : Targets(new vtkFXTranslucentTargets)
{
}

//------------------------------------------------------------------------------
vtkFXBodyThicknessPass::~vtkFXBodyThicknessPass()
{
  this->ReleaseWhileTheWindowLives();
  for (vtkTextureObject* texture : this->Measurements)
  {
    texture->Delete();
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->Delete();
  }
  for (auto& quad : this->Quads)
  {
    delete quad.second;
  }
}

//------------------------------------------------------------------------------
std::vector<vtkFXBodyThicknessPass::Body> vtkFXBodyThicknessPass::FindBodies(
  const vtkRenderState* s) const
{
  std::vector<Body> bodies;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    auto* actor = vtkActor::SafeDownCast(s->GetPropArray()[i]);
    if (!actor || !actor->GetVisibility() || !actor->HasTranslucentPolygonalGeometry())
    {
      continue; // an opaque body is drawn before this step: its effect says so
    }
    std::vector<vtkFXEffectStack*> stacks;
    const size_t first = bodies.size();
    std::vector<vtkFXEffect*> cutters;
    if (auto* mapper = vtkFXPolyDataMapper::SafeDownCast(actor->GetMapper()))
    {
      stacks.push_back(mapper->GetEffects());
    }
    if (vtkFXEffectStack* own = vtkFXEffectStack::Find(actor))
    {
      stacks.push_back(own);
    }
    for (vtkFXEffectStack* stack : stacks)
    {
      for (vtkFXEffect* effect : stack->ActiveEffects(actor))
      {
        // the effects say what they are: bodies measure paths, cutters remove parts of them
        if (effect->MeasuresPaths())
        {
          bodies.push_back({ actor, effect, {} });
        }
        else if (!effect->GetCutFractionCode("vtkfxCut_").empty())
        {
          cutters.push_back(effect);
        }
      }
    }
    for (size_t i = first; i < bodies.size(); ++i)
    {
      bodies[i].Cutters = cutters;
    }
  }
  return bodies;
}

//------------------------------------------------------------------------------
void vtkFXBodyThicknessPass::Render(const vtkRenderState* s)
{
  this->NumberOfMeasuredBodies = 0;
  if (!this->ShouldRender(s))
  {
    return;
  }
  const std::vector<Body> bodies = this->FindBodies(s);
  if (bodies.empty())
  {
    this->TranslucentPass->Render(s);
    this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  int width, height, x0, y0;
  vtkfx::GetTargetArea(s, width, height, x0, y0);
  this->Targets->Prepare(window, width, height, vtkFXTranslucentTargets::Accumulation);
  while (this->Measurements.size() < bodies.size())
  {
    this->Measurements.push_back(
      vtkfx::NewFloatTexture(window, width, height, GL_RGBA32F, GL_RGBA, 4));
  }
  if (width != this->Width || height != this->Height)
  {
    for (vtkTextureObject* texture : this->Measurements)
    {
      texture->Resize(width, height);
    }
    this->Width = width;
    this->Height = height;
  }

  // 1-2. every body measured and resolved into its own texture
  for (size_t i = 0; i < bodies.size(); ++i)
  {
    int rect[4];
    this->BodyRectangle(s, bodies[i], rect);
    this->MeasureBody(s, bodies[i], x0, y0, rect);
    this->ResolveBody(s, bodies[i], this->Measurements[i], rect);
  }
  // 3. the translucent geometry, each body reading its measurement
  for (size_t i = 0; i < bodies.size(); ++i)
  {
    this->Measurements[i]->Activate();
    bodies[i].Effect->SetMeasurement(bodies[i].Actor, this->Measurements[i]);
  }
  this->TranslucentPass->Render(s);
  for (size_t i = 0; i < bodies.size(); ++i)
  {
    bodies[i].Effect->SetMeasurement(bodies[i].Actor, nullptr);
    this->Measurements[i]->Deactivate();
  }
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
  this->NumberOfMeasuredBodies = static_cast<int>(bodies.size());
}

//------------------------------------------------------------------------------
void vtkFXBodyThicknessPass::BodyRectangle(const vtkRenderState* s, const Body& body, int rect[4])
{
  rect[0] = rect[1] = 0;
  rect[2] = this->Width;
  rect[3] = this->Height;
  const double* bounds = body.Actor->GetBounds();
  if (!bounds || !(bounds[0] <= bounds[1]))
  {
    return; // unknown: all of it
  }
  vtkRenderer* renderer = s->GetRenderer();
  vtkMatrix4x4* clip = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1.0, 1.0);
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double c[4];
    clip->MultiplyPoint(p, c);
    if (!(c[3] > 1e-12 * (std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]))))
    {
      return; // a corner at or behind the eye: all of it
    }
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], c[k] / c[3]);
      hi[k] = std::max(hi[k], c[k] / c[3]);
    }
  }
  // normalized device coordinates to pixels of the area, a pixel of margin
  const int size[2] = { this->Width, this->Height };
  for (int k = 0; k < 2; ++k)
  {
    const double from = std::floor((0.5 * lo[k] + 0.5) * size[k]) - 1;
    const double to = std::ceil((0.5 * hi[k] + 0.5) * size[k]) + 1;
    const int a = static_cast<int>(std::max(0.0, std::min(from, double(size[k]))));
    const int b = static_cast<int>(std::max(0.0, std::min(to, double(size[k]))));
    rect[k] = a;
    rect[2 + k] = std::max(0, b - a);
  }
}

//------------------------------------------------------------------------------
void vtkFXBodyThicknessPass::MeasureBody(
  const vtkRenderState* s, const Body& body, int x0, int y0, const int rect[4])
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  vtkOpenGLState::ScopedglClearColor clearColor(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglScissor scissorBox(state);
  // the body's part of the area alone (its bounds' projection): the clears,
  // the depth copy and the resolve cost what the body covers
  this->Targets->BeginAccumulation(window, x0, y0, rect); // the opaque depth copied in
  // crossings start at nothing: 0 to add to, -3e38 to take the maximum of
  const bool maximum = body.Effect->GetPathMeasurement() == vtkFXEffect::TwoDepths;
  const float nothing = -3.0e38f;
  const float crossings[4] = { maximum ? nothing : 0.0f, maximum ? nothing : 0.0f, 0.0f, 0.0f };
  const float none[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  glClearBufferfv(GL_COLOR, 0, crossings);
  glClearBufferfv(GL_COLOR, 1, none); // the fragments counted
  state->vtkglEnable(GL_DEPTH_TEST);  // hidden by the opaque scene: not seen, not measured
  state->vtkglDepthMask(GL_FALSE);    // every crossing of the body counts
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  glBlendEquationi(0, maximum ? GL_MAX : GL_FUNC_ADD);
  glBlendEquationi(1, GL_FUNC_ADD);

  // vtkOpenGLActor would write depth for a key a peeling pass left set
  vtkInformation* keys = body.Actor->GetPropertyKeys();
  const bool hadOverride = keys && keys->Has(vtkOpenGLActor::GLDepthMaskOverride());
  const int override = hadOverride ? keys->Get(vtkOpenGLActor::GLDepthMaskOverride()) : 0;
  if (hadOverride)
  {
    keys->Set(vtkOpenGLActor::GLDepthMaskOverride(), 0);
  }
  body.Effect->BeginMeasurement(body.Actor);
  body.Actor->RenderTranslucentPolygonalGeometry(renderer);
  body.Effect->EndMeasurement();
  if (hadOverride)
  {
    keys->Set(vtkOpenGLActor::GLDepthMaskOverride(), override);
  }

  glBlendEquationi(0, GL_FUNC_ADD);
  state->ResetGLBlendEquationState();
  this->Targets->EndAccumulation(window);
}

//------------------------------------------------------------------------------
void vtkFXBodyThicknessPass::ResolveBody(
  const vtkRenderState* s, const Body& body, vtkTextureObject* target, const int rect[4])
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  // the cutters' share of a ray, for the paths' open ends
  std::string cut;
  std::vector<std::string> prefixes;
  for (size_t j = 0; j < body.Cutters.size(); ++j)
  {
    prefixes.push_back("vtkfxCut" + std::to_string(j) + "_");
    cut += body.Cutters[j]->GetCutFractionCode(prefixes.back());
  }
  cut += "float CutFraction(vec3 O, vec3 D)\n{\n  return min(1.0, 0.0";
  for (const std::string& prefix : prefixes)
  {
    cut += " + " + prefix + "cutFraction(O, D)";
  }
  cut += ");\n}\n";
  if (this->Quads.size() >= 16 && !this->Quads.count(cut))
  {
    for (auto& old : this->Quads) // cutters edited again and again: a bounded cache
    {
      delete old.second;
    }
    this->Quads.clear();
  }
  vtkOpenGLQuadHelper*& quad = this->Quads[cut];
  if (!quad)
  {
    std::string source = vtkFXBodyThicknessResolveFS;
    vtkShaderProgram::Substitute(source, "//VTK::CutFraction::Dec", cut);
    quad = new vtkOpenGLQuadHelper(window, nullptr, source.c_str(), "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  if (!quad->Program)
  {
    return; // the cache reported the compile error
  }
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkOpenGLFramebufferObject::New();
    this->Framebuffer->SetContext(window);
  }
  state->PushFramebufferBindings();
  this->Framebuffer->Bind();
  this->Framebuffer->AddColorAttachment(0, target);
  this->Framebuffer->ActivateDrawBuffers(1);
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglScissor scissorBox(state);
    state->vtkglViewport(0, 0, this->Width, this->Height);
    state->vtkglScissor(rect[0], rect[1], rect[2], rect[3]); // outside it: never read
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // normalized device coordinates back to view coordinates, the camera's
    // projection for this renderer's aspect (as VTK draws it)
    vtkCamera* camera = renderer->GetActiveCamera();
    vtkNew<vtkMatrix4x4> inverse;
    inverse->DeepCopy(
      camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
    inverse->Invert();
    inverse->Transpose(); // SetUniformMatrix hands the rows to GL as its columns
    vtkShaderProgram* program = quad->Program;
    vtkTextureObject* accumulation = this->Targets->GetColor();
    vtkTextureObject* counts = this->Targets->GetWeights();
    vtkTextureObject* opaque = this->Targets->GetDepth();
    accumulation->Activate();
    counts->Activate();
    opaque->Activate();
    program->SetUniformi("accumulation", accumulation->GetTextureUnit());
    program->SetUniformi("counts", counts->GetTextureUnit());
    program->SetUniformi("opaqueDepth", opaque->GetTextureUnit());
    program->SetUniformMatrix("inverseProjection", inverse);
    program->SetUniformi("mode", body.Effect->GetPathMeasurement());
    program->SetUniformi("parallel", camera->GetParallelProjection() ? 1 : 0);
    for (size_t j = 0; j < body.Cutters.size(); ++j)
    {
      body.Cutters[j]->SetUniforms(program, prefixes[j], body.Actor);
      body.Cutters[j]->SetRendererUniforms(program, prefixes[j], body.Actor, renderer);
    }
    quad->Render();
    opaque->Deactivate();
    counts->Deactivate();
    accumulation->Deactivate();
  }
  this->Framebuffer->RemoveColorAttachment(0);
  state->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkFXBodyThicknessPass::ReleaseOwnResources(vtkWindow* w)
{
  this->Targets->Release(w);
  for (vtkTextureObject* texture : this->Measurements)
  {
    texture->ReleaseGraphicsResources(w);
    texture->Delete();
  }
  this->Measurements.clear();
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(w);
    this->Framebuffer->Delete();
    this->Framebuffer = nullptr;
  }
  for (auto& quad : this->Quads)
  {
    delete quad.second; // its program belongs to the window's shader cache
  }
  this->Quads.clear();
  this->Width = this->Height = 0;
}

//------------------------------------------------------------------------------
void vtkFXBodyThicknessPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfMeasuredBodies: " << this->NumberOfMeasuredBodies << "\n";
}
