#include "vtkFXPerPixelListPass.h"

#include "vtkFXPerPixelListAppend.h"       // GLSL: the append step
#include "vtkFXPerPixelListNodes.h"        // GLSL: the lists' buffers
#include "vtkFXPerPixelListResolveCS.h"    // GLSL: the sort and composite
#include "vtkFXPerPixelListStatistics.h"   // what a frame did
#include "vtkFXPremultipliedCompositeFS.h" // GLSL: the sorted result over the scene
#include "vtkFXRenderTarget.h"             // the area drawn
#include "vtkFXTranslucentTargets.h"       // the resolved image and its composite
#include "vtkFXWeightedBlendPass.h"        // the fallback
#include "vtkObjectFactory.h"              // for vtkStandardNewMacro
#include "vtkOpenGLRenderWindow.h"         // state, shader cache
#include "vtkOpenGLShaderCache.h"          // ReleaseCurrentShader
#include "vtkOpenGLState.h"                // depth and colour state
#include "vtkRenderState.h"                // the renderer
#include "vtkRenderer.h"                   // the window
#include "vtkShaderProgram.h"              // Substitute, uniforms
#include "vtkTextureObject.h"              // the list heads
#include "vtkfxOpenGL.h"                   // GL 4.3 entry points

#include <cmath>   // HUGE_VAL, isfinite
#include <cstring> // memcpy
#include <sstream> // the fallback's reason

vtkStandardNewMacro(vtkFXPerPixelListPass);

//------------------------------------------------------------------------------
vtkFXPerPixelListPass::vtkFXPerPixelListPass()
  : Targets(new vtkFXTranslucentTargets)
{
}

//------------------------------------------------------------------------------
vtkFXPerPixelListPass::~vtkFXPerPixelListPass()
{
  this->ReleaseWhileTheWindowLives();
  if (this->HeadTexture)
  {
    this->HeadTexture->Delete();
  }
}

//------------------------------------------------------------------------------
vtkFXPerPixelListStatistics* vtkFXPerPixelListPass::GetLastFrameStatistics()
{
  return this->Statistics;
}

//------------------------------------------------------------------------------
vtkFXWeightedBlendPass* vtkFXPerPixelListPass::GetFallbackPass()
{
  return this->Fallback;
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::SetTranslucentPass(vtkRenderPass* pass)
{
  this->Superclass::SetTranslucentPass(pass);
  this->Fallback->SetTranslucentPass(pass);
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::Render(const vtkRenderState* s)
{
  this->Statistics->Reset();
  if (!this->ShouldRender(s))
  {
    return;
  }
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  int width, height;
  vtkfx::GetTargetArea(s, width, height, this->ViewportOrigin[0], this->ViewportOrigin[1]);
  vtkOpenGLState::ScopedglViewport viewport(window->GetState());
  window->GetState()->vtkglViewport(
    this->ViewportOrigin[0], this->ViewportOrigin[1], width, height);

  // 1. append, 2. grow the pool to the need and append again, or fall back
  this->MakeLists(window, width, height);
  vtkIdType fragments = this->AppendFragments(s);
  if (fragments > this->NodeCapacity)
  {
    if (this->FallBack(s, fragments))
    {
      return;
    }
    this->AllocateNodes(fragments + fragments / 4);
    fragments = this->AppendFragments(s);
  }
  this->Statistics->SetFragments(fragments);
  this->Statistics->SetNodeCapacity(this->NodeCapacity);
  // 3. sort and composite each list: first with the resolve that held the
  // last frame's deepest pixel (4 layers by selection, 16 to 128 in a local
  // array), then, where a pixel was deeper, again with 128 (the lists are
  // still there): exact to 128 layers either way
  int layers = 4;
  while (layers < 128 && layers < this->LastDeepestPixel)
  {
    layers = layers == 4 ? 16 : 2 * layers;
  }
  unsigned int program = this->ResolveProgramFor(layers);
  if (program)
  {
    this->Targets->Prepare(window, width, height, vtkFXTranslucentTargets::ColorOnly);
    this->Resolve(window, width, height, program);
    if (layers < 128 && this->Statistics->GetPixelsOverSortLimit() > 0)
    {
      program = this->ResolveProgramFor(128);
      this->Resolve(window, width, height, program);
    }
    this->LastDeepestPixel = this->Statistics->GetDeepestPixel();
  }
  // 4. the result over the scene
  if (program)
  {
    this->Targets->Composite(
      window, vtkFXPremultipliedCompositeFS, this->ViewportOrigin[0], this->ViewportOrigin[1]);
  }
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::MakeLists(vtkOpenGLRenderWindow* window, int width, int height)
{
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
  }
  if (!this->HeadTexture->GetHandle())
  {
    this->HeadTexture->SetContext(window);
    createHeads();
    // counters: fragments, pixels over the sort limit, pixels sorted
    glGenBuffers(1, &this->CounterBuffer);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, 3 * sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
    glGenBuffers(1, &this->StatisticsBuffer);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, 2 * sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
    glGenBuffers(1, &this->NodeBuffer);
    this->NodeCapacity = 0;
  }
  else if (static_cast<int>(this->HeadTexture->GetWidth()) != width ||
    static_cast<int>(this->HeadTexture->GetHeight()) != height)
  {
    this->HeadTexture->ReleaseGraphicsResources(window);
    createHeads();
  }
  if (this->NodeCapacity == 0)
  {
    this->AllocateNodes(std::max<vtkIdType>(1024, vtkIdType(width) * height)); // grows to the need
  }
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::AllocateNodes(vtkIdType nodes)
{
  this->NodeCapacity = std::min(nodes, this->MaximumNumberOfNodes);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->NodeBuffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, this->NodeCapacity * 32, nullptr, GL_DYNAMIC_COPY);
}

//------------------------------------------------------------------------------
vtkIdType vtkFXPerPixelListPass::AppendFragments(const vtkRenderState* s)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  // empty lists and zero counts
  const GLuint empty = 0xFFFFFFFFu;
  glClearTexImage(this->HeadTexture->GetHandle(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
  const GLuint zeros[3] = { 0, 0, 0 }; // fragments, pixels over the sort limit, pixels sorted
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(zeros), zeros);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
  // the deepest pixel, weighted blending's bound
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 2 * sizeof(GLuint), zeros);
  // VTK tracks none of these bindings: bind them before the draws
  glBindImageTexture(0, this->HeadTexture->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->NodeBuffer);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, this->CounterBuffer);
  {
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    state->vtkglEnable(GL_DEPTH_TEST); // early fragment tests against the opaque depth
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // lists only
    this->PreRender(s);                                            // our shader hooks
    this->TranslucentPass->Render(s);
    this->PostRender(s);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
    GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint count = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(count), &count);
  return count;
}

//------------------------------------------------------------------------------
bool vtkFXPerPixelListPass::FallBack(const vtkRenderState* s, vtkIdType needed)
{
  if (needed <= this->MaximumNumberOfNodes)
  {
    return false; // the pool can grow to it
  }
  ++this->NumberOfOverflows;
  std::ostringstream why;
  why << needed << " translucent fragments exceed MaximumNumberOfNodes ("
      << this->MaximumNumberOfNodes << ")";
  vtkWarningMacro(<< "per-pixel lists: " << why.str()
                  << ": this frame is drawn with the weighted method");
  this->Statistics->SetFragments(needed);
  this->Statistics->SetNodeCapacity(this->NodeCapacity);
  this->Statistics->SetFallback(why.str());
  this->Fallback->Render(s);
  this->NumberOfRenderedProps = this->Fallback->GetNumberOfRenderedProps();
  return true;
}

//------------------------------------------------------------------------------
unsigned int vtkFXPerPixelListPass::ResolveProgramFor(int layers)
{
  // A compute shader: a fragment-shader resolve on llvmpipe read stale links
  // in some 4x4 blocks; the compute path does not go through the rasterizer.
  static const int limits[5] = { 4, 16, 32, 64, 128 };
  const int slot = layers <= 4 ? 0 : layers <= 16 ? 1 : layers <= 32 ? 2 : layers <= 64 ? 3 : 4;
  if (this->ResolvePrograms[slot])
  {
    return this->ResolvePrograms[slot];
  }
  std::string source =
    std::string(slot == 0 ? "#define VTKFX_SELECT\n" : "") + vtkFXPerPixelListResolveCS;
  vtkShaderProgram::Substitute(source, "//VTKFX::Nodes", vtkFXPerPixelListNodes);
  vtkShaderProgram::Substitute(source, "#define VTKFX_MAX_LAYERS 128",
    "#define VTKFX_MAX_LAYERS " + std::to_string(limits[slot]));
  std::string log;
  this->ResolvePrograms[slot] = vtkfx::MakeComputeProgram(source, log);
  if (!this->ResolvePrograms[slot])
  {
    vtkErrorMacro(<< "per-pixel lists: the resolve compute shader failed to compile:\n" << log);
  }
  return this->ResolvePrograms[slot];
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::Resolve(
  vtkOpenGLRenderWindow* window, int width, int height, unsigned int program)
{
  // this resolve's counts from 0 (the fragment count, at offset 0, stays)
  const GLuint zeros[2] = { 0, 0 };
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, sizeof(GLuint), sizeof(zeros), zeros);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zeros), zeros);
  window->GetShaderCache()->ReleaseCurrentShader(); // VTK must rebind its own next
  glUseProgram(program);
  glUniform1i(
    glGetUniformLocation(program, "vtkfxNodeCapacity"), static_cast<GLint>(this->NodeCapacity));
  glUniform2i(glGetUniformLocation(program, "vtkfxViewportSize"), width, height);
  glBindImageTexture(0, this->HeadTexture->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(
    1, this->Targets->GetColor()->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->NodeBuffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, this->StatisticsBuffer);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, this->CounterBuffer);
  glDispatchCompute((width + 7) / 8, (height + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
    GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  // what the frame did
  GLuint counters[3] = { 0, 0, 0 };
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(counters), counters);
  GLuint statistics[2] = { 0, 0 }; // the deepest pixel, weighted blending's bound's bits
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->StatisticsBuffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(statistics), statistics);
  const GLuint deepest = statistics[0];
  float weighted = 0.0f;
  std::memcpy(&weighted, &statistics[1], sizeof(weighted));
  this->Statistics->SetWeightedErrorBound(std::isfinite(weighted) ? weighted : HUGE_VAL);
  this->Statistics->SetPixelsOverSortLimit(counters[1]);
  this->Statistics->SetPixelsSorted(counters[2]);
  this->Statistics->SetDeepestPixel(deepest);
}

//------------------------------------------------------------------------------
bool vtkFXPerPixelListPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fs, vtkAbstractMapper*, vtkProp*)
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
  vtkShaderProgram::Substitute(
    fs, "//VTK::DepthPeeling::Dec", std::string(vtkFXPerPixelListNodes) + vtkFXPerPixelListAppend);
  vtkShaderProgram::Substitute(
    fs, "//VTK::DepthPeeling::Impl", "  vtkfxAppendFragment(gl_FragData[0]);\n");
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXPerPixelListPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (program->IsUniformUsed("vtkfxNodeCapacity"))
  {
    program->SetUniformi("vtkfxNodeCapacity", static_cast<int>(this->NodeCapacity));
    program->SetUniform2i("vtkfxOrigin", this->ViewportOrigin);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::ReleaseOwnResources(vtkWindow* w)
{
  this->Fallback->ReleaseGraphicsResources(w);
  this->Targets->Release(w);
  for (unsigned int& program : this->ResolvePrograms)
  {
    if (program)
    {
      glDeleteProgram(program);
      program = 0;
    }
  }
  if (this->HeadTexture && this->HeadTexture->GetHandle())
  {
    this->HeadTexture->ReleaseGraphicsResources(w);
    glDeleteBuffers(1, &this->NodeBuffer);
    glDeleteBuffers(1, &this->CounterBuffer);
    glDeleteBuffers(1, &this->StatisticsBuffer);
    this->NodeBuffer = this->CounterBuffer = this->StatisticsBuffer = 0;
    this->NodeCapacity = 0;
  }
}

//------------------------------------------------------------------------------
void vtkFXPerPixelListPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumNumberOfNodes: " << this->MaximumNumberOfNodes << "\n";
  os << indent << "NodeCapacity: " << this->NodeCapacity << "\n";
  os << indent << "NumberOfOverflows: " << this->NumberOfOverflows << "\n";
  os << indent << "LastFrameStatistics:\n";
  this->Statistics->PrintSelf(os, indent.GetNextIndent());
  os << indent << "FallbackPass:\n";
  this->Fallback->PrintSelf(os, indent.GetNextIndent());
}
