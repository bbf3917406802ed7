#include "vtkFXOrderIndependentPass.h"

#include "vtkCamera.h"                     // clipping range for the depth weights
#include "vtkDualDepthPeelingPass.h"       // the Peeling method
#include "vtkFXLinkedListNodes.h"          // GLSL: the exact method's buffers
#include "vtkFXLinkedListResolveCS.h"      // GLSL: its sort and composite
#include "vtkFXPerPixelListStatistics.h"   // what the exact method did
#include "vtkFXPremultipliedCompositeFS.h" // GLSL: the sorted result over the scene
#include "vtkFXRenderTarget.h"             // the area drawn, a depth texture a blit can fill
#include "vtkFXWeightedBlendFinalFS.h"     // GLSL: the final composite
#include "vtkFXWeightedBlendWeights.h"     // GLSL: the paper's weight functions
#include "vtkObjectFactory.h"              // for vtkStandardNewMacro
#include "vtkOpenGLFramebufferObject.h"    // the accumulation targets
#include "vtkOpenGLQuadHelper.h"           // the final full-screen quad
#include "vtkOpenGLRenderWindow.h"         // state
#include "vtkOpenGLShaderCache.h"          // the final quad's program
#include "vtkOpenGLState.h"                // blend and depth state
#include "vtkProp.h"                       // HasTranslucentPolygonalGeometry
#include "vtkRenderState.h"                // props and renderer
#include "vtkRenderer.h"                   // viewport, camera
#include "vtkShaderProgram.h"              // Substitute, uniforms
#include "vtkTextureObject.h"              // the accumulation targets
#include "vtk_glew.h"                      // GL enums

#include <sstream> // the fallback's reason

vtkStandardNewMacro(vtkFXOrderIndependentPass);

//------------------------------------------------------------------------------
vtkFXOrderIndependentPass::vtkFXOrderIndependentPass()
{
  this->CodeTime.Modified();
}

//------------------------------------------------------------------------------
vtkFXOrderIndependentPass::~vtkFXOrderIndependentPass()
{
  // The GL names below live in the window's context: a pass replaced in a
  // renderer that still draws used to leave its node pool behind (8 MiB at
  // 512x512 each time; the soak test found it).
  if (this->ContextWindow)
  {
    auto* window = static_cast<vtkOpenGLRenderWindow*>(this->ContextWindow.GetPointer());
    window->PushContext();
    this->ReleaseOwnResources(window);
    window->PopContext();
  }
  this->SetTranslucentPass(nullptr);
  if (this->PeelingPass)
  {
    this->PeelingPass->Delete();
  }
  for (vtkTextureObject* texture :
    { this->AccumulationTexture, this->WeightTexture, this->DepthTexture })
  {
    if (texture)
    {
      texture->Delete();
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->Delete();
  }
  delete this->FinalQuad;
  delete this->CompositeQuad;
  if (this->HeadTexture)
  {
    this->HeadTexture->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetTranslucentPass(vtkRenderPass* pass)
{
  vtkSetObjectBodyMacro(TranslucentPass, vtkRenderPass, pass);
  if (this->PeelingPass)
  {
    this->PeelingPass->SetTranslucentPass(pass);
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetMethod(int method)
{
  method = std::max(static_cast<int>(Additive), std::min(method, static_cast<int>(Exact)));
  if (method != this->Method)
  {
    this->Method = method;
    this->CodeTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXOrderIndependentPass::GetMethodAsString(int method)
{
  switch (method)
  {
    case Additive:
      return "additive";
    case Multiplicative:
      return "multiplicative";
    case Book:
      return "book";
    case Weighted:
      return "weighted";
    case Peeling:
      return "peeling";
    default:
      return "exact";
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetWeightFunction(int function)
{
  if (function != 0 && (function < 7 || function > 10))
  {
    vtkErrorMacro(<< "WeightFunction " << function
                  << " is not one of McGuire and Bavoil's equations 7-10, nor 0 (w = 1)");
    return;
  }
  if (function != this->WeightFunction)
  {
    this->WeightFunction = function; // a uniform: no rebuild
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetActiveMethod(int method)
{
  if (method != this->ActiveMethod)
  {
    this->ActiveMethod = method; // the code the hooks write changes
    this->CodeTime.Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFXOrderIndependentPass::GetShaderStageMTime()
{
  return this->CodeTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->TranslucentPass)
  {
    vtkWarningMacro(<< "no TranslucentPass delegate: nothing is rendered");
    return;
  }
  bool translucent = false;
  for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
  {
    translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
  }
  if (!translucent)
  {
    return; // no extra work without translucent geometry
  }
  this->ContextWindow = s->GetRenderer()->GetRenderWindow();
  int method = this->Method;
  if (method == Peeling && s->GetRenderer()->GetRenderWindow()->GetMultiSamples() > 1)
  {
    // VTK 9.1's vtkDualDepthPeelingPass draws wrong pixels inside surfaces
    // with multisampling (plain VTK as well: Testing/Unit/TestWindowChanges.cxx)
    if (!this->WarnedPeelingMultisampled)
    {
      vtkWarningMacro(<< "the peeling method does not work with multisampling (VTK 9.1's dual "
                         "depth peeling); drawing with the exact method while the window has "
                      << s->GetRenderer()->GetRenderWindow()->GetMultiSamples() << " samples");
      this->WarnedPeelingMultisampled = true;
    }
    method = Exact;
  }
  this->SetActiveMethod(method);
  switch (method)
  {
    case Peeling:
      this->RenderPeeling(s);
      break;
    case Weighted:
      this->RenderWeighted(s);
      break;
    case Exact:
      this->RenderExact(s);
      break;
    default:
      this->RenderBlended(s);
      break;
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderBlended(const vtkRenderState* s)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  // every state this pass changes is given back as it was
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST); // against the opaque depth; translucent actors do not write it
  // The framebuffer's alpha is coverage in every method: a' = a + a_dst (1 - a).
  if (this->Method == Multiplicative || this->Method == Book)
  {
    state->vtkglBlendFuncSeparate(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->TranslucentPass->Render(s);
  }
  if (this->Method == Additive || this->Method == Book)
  {
    // in the book's two passes coverage was counted by the first
    state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, this->Method == Book ? GL_ZERO : GL_ONE,
      this->Method == Book ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
    this->TranslucentPass->Render(s);
  }
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderPeeling(const vtkRenderState* s)
{
  if (!this->PeelingPass)
  {
    this->PeelingPass = vtkDualDepthPeelingPass::New();
    this->PeelingPass->SetTranslucentPass(this->TranslucentPass);
  }
  this->PeelingPass->SetMaximumNumberOfPeels(this->NumberOfPeels);
  this->PeelingPass->SetOcclusionRatio(0.0);
  this->PeelingPass->Render(s);
  this->NumberOfRenderedProps = this->PeelingPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::MakeTargets(vtkOpenGLRenderWindow* window, int width, int height)
{
  vtkOpenGLState* state = window->GetState();
  // Lazily made targets: 32-bit float accumulation (weights up to 3e3 times
  // many layers overflow half floats), a weight sum, and a depth copy.
  if (!this->Framebuffer)
  {
    this->AccumulationTexture =
      vtkfx::NewFloatTexture(window, width, height, GL_RGBA32F, GL_RGBA, 4);
    this->WeightTexture = vtkfx::NewFloatTexture(window, width, height, GL_R32F, GL_RED, 1);
    this->DepthTexture = vtkTextureObject::New();
    this->DepthTexture->SetContext(window);
    // the opaque depth is blitted into it
    vtkfx::AllocateDepthLikeReadFramebuffer(this->DepthTexture, width, height);
    this->Framebuffer = vtkOpenGLFramebufferObject::New();
    this->Framebuffer->SetContext(window);
    state->PushFramebufferBindings();
    this->Framebuffer->Bind();
    this->Framebuffer->AddDepthAttachment(this->DepthTexture);
    this->Framebuffer->AddColorAttachment(0, this->AccumulationTexture);
    this->Framebuffer->AddColorAttachment(1, this->WeightTexture);
    state->PopFramebufferBindings();
  }
  else
  {
    this->AccumulationTexture->Resize(width, height);
    this->WeightTexture->Resize(width, height);
    this->DepthTexture->Resize(width, height);
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderWeighted(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int width, height, x0, y0;
  vtkfx::GetTargetArea(s, width, height, x0, y0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->GetClippingRange(this->ClippingRange);
  this->ParallelProjection = camera->GetParallelProjection() != 0;

  this->MakeTargets(window, width, height);

  // every state this pass changes is given back as it was
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  vtkOpenGLState::ScopedglClearColor clearColor(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunction(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->PushFramebufferBindings();
  this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  this->Framebuffer->ActivateDrawBuffers(2);
  state->vtkglViewport(0, 0, width, height);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0); // revealage starts at 1, sums at 0
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // the opaque depth, so that hidden translucent fragments are rejected
  state->vtkglBlitFramebuffer(
    x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  this->Framebuffer->Bind();

  this->PreRender(s); // our shader hooks on every prop
  this->InWeightedStep = true;
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  // rgb: sums (w a C into target 0, w a into target 1); a: revealage prod(1 - a)
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  this->TranslucentPass->Render(s);
  this->InWeightedStep = false;
  this->PostRender(s);
  state->PopFramebufferBindings();

  // Composite over what is drawn, as premultiplied alpha.
  state->vtkglViewport(x0, y0, width, height);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDepthFunc(GL_ALWAYS);
  if (!this->FinalQuad)
  {
    this->FinalQuad = new vtkOpenGLQuadHelper(window, nullptr, vtkFXWeightedBlendFinalFS, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->FinalQuad->Program);
  }
  if (this->FinalQuad->Program)
  {
    this->AccumulationTexture->Activate();
    this->WeightTexture->Activate();
    this->FinalQuad->Program->SetUniformi(
      "accumulation", this->AccumulationTexture->GetTextureUnit());
    this->FinalQuad->Program->SetUniformi("weights", this->WeightTexture->GetTextureUnit());
    this->FinalQuad->Render();
    this->AccumulationTexture->Deactivate();
    this->WeightTexture->Deactivate();
  }
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
bool vtkFXOrderIndependentPass::AppendFragments(const vtkRenderState* s, int width, int height)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  // empty lists and a zero count
  const GLuint empty = 0xFFFFFFFFu;
  glClearTexImage(this->HeadTexture->GetHandle(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
  const GLuint zeros[3] = { 0, 0, 0 }; // fragments, pixels over the sort limit, pixels sorted
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(zeros), zeros);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(GLuint), zeros); // the deepest pixel
  // VTK tracks none of these bindings: bind them before the draws
  glBindImageTexture(0, this->HeadTexture->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->NodeBuffer);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, this->CounterBuffer);

  this->PreRender(s);
  this->InExactStep = true;

  {
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    state->vtkglEnable(GL_DEPTH_TEST); // early fragment tests against the opaque depth
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // lists only
    this->TranslucentPass->Render(s);
  }
  this->InExactStep = false;
  this->PostRender(s);

  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
    GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint count = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(count), &count);
  this->LastNumberOfFragments = count;
  (void)width;
  (void)height;
  return count <= static_cast<GLuint>(this->NodeCapacity);
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderExact(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int width, height;
  vtkfx::GetTargetArea(s, width, height, this->ViewportOrigin[0], this->ViewportOrigin[1]);
  this->Statistics->Reset();

  // Lazily made: the list heads (one uint a pixel), the node pool and the counters.
  // The formats go before every creation: vtkTextureObject's
  // ReleaseGraphicsResources resets them (a resize used to leave IF=0).
  auto createHeads = [&]() {
    this->HeadTexture->SetInternalFormat(GL_R32UI);
    this->HeadTexture->SetFormat(GL_RED_INTEGER);
    this->HeadTexture->SetDataType(GL_UNSIGNED_INT);
    this->HeadTexture->Create2DFromRaw(width, height, 1, VTK_UNSIGNED_INT, nullptr);
  };
  if (!this->HeadTexture)
  {
    this->HeadTexture = vtkTextureObject::New();
    this->HeadTexture->SetContext(window);
    createHeads();
    glGenBuffers(1, &this->CounterBuffer);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, 3 * sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
    glGenBuffers(1, &this->StatisticsBuffer);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
    glGenBuffers(1, &this->NodeBuffer);
    this->NodeCapacity = 0;
  }
  else if (static_cast<int>(this->HeadTexture->GetWidth()) != width ||
    static_cast<int>(this->HeadTexture->GetHeight()) != height)
  {
    this->HeadTexture->ReleaseGraphicsResources(window);
    createHeads();
  }
  auto allocate = [&](vtkIdType nodes) {
    this->NodeCapacity = std::min(nodes, this->MaximumNumberOfNodes);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->NodeBuffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, this->NodeCapacity * 32, nullptr, GL_DYNAMIC_COPY);
  };
  if (this->NodeCapacity == 0)
  {
    allocate(std::max<vtkIdType>(1024, vtkIdType(width) * height)); // grows to the need
  }

  state->vtkglViewport(this->ViewportOrigin[0], this->ViewportOrigin[1], width, height);
  if (!this->AppendFragments(s, width, height))
  {
    // the pool was too small for this frame: grow it to what was counted and
    // draw the frame again, or, beyond the maximum, fall back for the frame
    const vtkIdType needed = this->LastNumberOfFragments;
    if (needed > this->MaximumNumberOfNodes)
    {
      ++this->NumberOfOverflows;
      std::ostringstream why;
      why << needed << " translucent fragments exceed MaximumNumberOfNodes ("
          << this->MaximumNumberOfNodes << ")";
      vtkWarningMacro(<< "exact OIT: " << why.str()
                      << ": this frame is drawn with the weighted method");
      this->Statistics->SetFragments(needed);
      this->Statistics->SetNodeCapacity(this->NodeCapacity);
      this->Statistics->SetFallback(why.str());
      this->SetActiveMethod(Weighted); // its shaders, for this frame
      this->RenderWeighted(s);
      return;
    }
    allocate(needed + needed / 4);
    this->AppendFragments(s, width, height);
  }

  // Resolve in a compute shader (raw GL: VTK 9.1 has no compute wrapper): sort
  // each pixel's list and composite it front to back into a float image.
  // (A fragment-shader resolve on llvmpipe read stale links in some 4x4
  // blocks; the compute path does not go through the rasterizer.)
  if (!this->ResolveProgram)
  {
    std::string source = std::string("#version 430 core\n") + vtkFXLinkedListResolveCS;
    vtkShaderProgram::Substitute(source, "//VTKFX::Nodes", vtkFXLinkedListNodes);
    const char* text = source.c_str();
    const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok)
    {
      char log[4096] = { 0 };
      glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
      vtkErrorMacro(<< "exact OIT: the resolve compute shader failed to compile:\n" << log);
      glDeleteShader(shader);
      return;
    }
    this->ResolveProgram = glCreateProgram();
    glAttachShader(this->ResolveProgram, shader);
    glLinkProgram(this->ResolveProgram);
    glDeleteShader(shader);
  }
  this->MakeTargets(window, width, height);
  window->GetShaderCache()->ReleaseCurrentShader(); // VTK must rebind its own next
  glUseProgram(this->ResolveProgram);
  glUniform1i(glGetUniformLocation(this->ResolveProgram, "vtkfxNodeCapacity"),
    static_cast<GLint>(this->NodeCapacity));
  glUniform2i(glGetUniformLocation(this->ResolveProgram, "vtkfxViewportSize"), width, height);
  glBindImageTexture(0, this->HeadTexture->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(
    1, this->AccumulationTexture->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->NodeBuffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, this->StatisticsBuffer);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, this->CounterBuffer);
  glDispatchCompute((width + 7) / 8, (height + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
    GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  GLuint counters[3] = { 0, 0, 0 };
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(counters), counters);
  GLuint deepest = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(deepest), &deepest);
  this->LastNumberOfDeepPixels = counters[1];
  this->Statistics->SetFragments(this->LastNumberOfFragments);
  this->Statistics->SetNodeCapacity(this->NodeCapacity);
  this->Statistics->SetPixelsOverSortLimit(counters[1]);
  this->Statistics->SetPixelsSorted(counters[2]);
  this->Statistics->SetDeepestPixel(deepest);

  state->vtkglViewport(this->ViewportOrigin[0], this->ViewportOrigin[1], width, height);
  if (!this->CompositeQuad)
  {
    this->CompositeQuad =
      new vtkOpenGLQuadHelper(window, nullptr, vtkFXPremultipliedCompositeFS, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->CompositeQuad->Program);
  }
  if (this->CompositeQuad->Program)
  {
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglDepthFunc depthFunction(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglDepthFunc(GL_ALWAYS); // over everything drawn: the lists were depth-tested
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->AccumulationTexture->Activate();
    this->CompositeQuad->Program->SetUniformi(
      "composite", this->AccumulationTexture->GetTextureUnit());
    this->CompositeQuad->Render();
    this->AccumulationTexture->Deactivate();
  }
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
bool vtkFXOrderIndependentPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fs, vtkAbstractMapper*, vtkProp*)
{
  if (this->ActiveMethod == Exact)
  {
    // GL 4.3 features under VTK's "#version 150": the ARB extensions go right
    // after the version line (the cache writes it at this tag, after us)
    vtkShaderProgram::Substitute(fs, "//VTK::System::Dec",
      "//VTK::System::Dec\n"
      "#extension GL_ARB_shader_storage_buffer_object : require\n"
      "#extension GL_ARB_shader_atomic_counters : require\n"
      "#extension GL_ARB_shader_image_load_store : require\n"
      "#extension GL_ARB_shading_language_420pack : require\n"
      "#extension GL_ARB_shader_bit_encoding : require\n"
      "#extension GL_ARB_gpu_shader5 : require\n"); // gl_SampleMaskIn
    vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Dec",
      std::string("// vtkfx exact OIT: hidden fragments never reach the lists\n"
                  "layout(early_fragment_tests) in;\n"
                  "layout(binding = 0, offset = 0) uniform atomic_uint vtkfxFragmentCount;\n") +
        vtkFXLinkedListNodes);
    // With multisampling, a pixel on the edge two triangles share runs the
    // shader for both: only the fragment that covers sample 0 joins the list,
    // as one fragment a surface would without multisampling.
    vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Impl",
      "  if ((gl_SampleMaskIn[0] & 1) != 0)\n"
      "  {\n"
      "    uint index = atomicCounterIncrement(vtkfxFragmentCount);\n"
      "    if (index < uint(vtkfxNodeCapacity))\n"
      "    {\n"
      "      uint previous = imageAtomicExchange(vtkfxHeads, ivec2(gl_FragCoord.xy) - vtkfxOrigin, "
      "index);\n"
      "      vtkfxNodes[index].color = gl_FragData[0];\n"
      "      vtkfxNodes[index].link = uvec4(floatBitsToUint(gl_FragCoord.z), previous, 0u, 0u);\n"
      "    }\n"
      "  }\n");
    return true;
  }
  if (this->ActiveMethod != Weighted)
  {
    return true;
  }
  vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Dec",
    std::string("uniform int vtkfxOITWeightFunction;\nuniform vec3 vtkfxOITDepthRange;\n") +
      vtkFXWeightedBlendWeights);
  // view-space depth from the window depth and the clipping range
  vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Impl",
    "  {\n"
    "    float a = gl_FragData[0].a;\n"
    "    float n = vtkfxOITDepthRange.x, f = vtkfxOITDepthRange.y, d = gl_FragCoord.z;\n"
    "    float z = (vtkfxOITDepthRange.z > 0.5) ? n + d * (f - n)\n"
    "      : 2.0 * n * f / ((f + n) - (2.0 * d - 1.0) * (f - n));\n"
    "    float w = vtkfxOITWeight(vtkfxOITWeightFunction, a, z, d);\n"
    "    gl_FragData[0] = vec4(gl_FragData[0].rgb * a * w, a);\n"
    "    gl_FragData[1].r = a * w;\n"
    "  }\n");
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXOrderIndependentPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (this->InExactStep && program->IsUniformUsed("vtkfxNodeCapacity"))
  {
    program->SetUniformi("vtkfxNodeCapacity", static_cast<int>(this->NodeCapacity));
    program->SetUniform2i("vtkfxOrigin", this->ViewportOrigin);
  }
  if (this->InWeightedStep && program->IsUniformUsed("vtkfxOITWeightFunction"))
  {
    program->SetUniformi("vtkfxOITWeightFunction", this->WeightFunction);
    const float range[3] = { static_cast<float>(this->ClippingRange[0]),
      static_cast<float>(this->ClippingRange[1]), this->ParallelProjection ? 1.0f : 0.0f };
    program->SetUniform3f("vtkfxOITDepthRange", range);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->TranslucentPass)
  {
    this->TranslucentPass->ReleaseGraphicsResources(w);
  }
  this->ReleaseOwnResources(w);
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::ReleaseOwnResources(vtkWindow* w)
{
  this->ContextWindow = nullptr;
  if (this->PeelingPass)
  {
    this->PeelingPass->ReleaseGraphicsResources(w);
  }
  for (vtkTextureObject* texture :
    { this->AccumulationTexture, this->WeightTexture, this->DepthTexture })
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(w);
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(w);
    this->Framebuffer->Delete();
    this->Framebuffer = nullptr;
    for (vtkTextureObject** texture :
      { &this->AccumulationTexture, &this->WeightTexture, &this->DepthTexture })
    {
      (*texture)->Delete();
      *texture = nullptr;
    }
  }
  delete this->FinalQuad;
  this->FinalQuad = nullptr;
  if (this->ResolveProgram)
  {
    glDeleteProgram(this->ResolveProgram);
    this->ResolveProgram = 0;
  }
  delete this->CompositeQuad;
  this->CompositeQuad = nullptr;
  if (this->HeadTexture)
  {
    this->HeadTexture->ReleaseGraphicsResources(w);
    this->HeadTexture->Delete();
    this->HeadTexture = nullptr;
    glDeleteBuffers(1, &this->NodeBuffer);
    glDeleteBuffers(1, &this->CounterBuffer);
    glDeleteBuffers(1, &this->StatisticsBuffer);
    this->NodeBuffer = this->CounterBuffer = this->StatisticsBuffer = 0;
    this->NodeCapacity = 0;
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodAsString(this->Method) << "\n";
  os << indent << "WeightFunction: " << this->WeightFunction << "\n";
  os << indent << "NumberOfPeels: " << this->NumberOfPeels << "\n";
  os << indent << "MaximumNumberOfNodes: " << this->MaximumNumberOfNodes << "\n";
  os << indent << "NodeCapacity: " << this->NodeCapacity << "\n";
  os << indent << "LastNumberOfFragments: " << this->LastNumberOfFragments << "\n";
  os << indent << "LastNumberOfDeepPixels: " << this->LastNumberOfDeepPixels << "\n";
  os << indent << "NumberOfOverflows: " << this->NumberOfOverflows << "\n";
  os << indent << "LastFrameStatistics:\n";
  this->Statistics->PrintSelf(os, indent.GetNextIndent());
  os << indent << "TranslucentPass: " << (this->TranslucentPass ? "set" : "(none)") << "\n";
}
