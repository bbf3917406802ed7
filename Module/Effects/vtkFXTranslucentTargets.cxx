#include "vtkFXTranslucentTargets.h"

#include "vtkFXRenderTarget.h"          // float textures, a depth a blit can fill
#include "vtkOpenGLFramebufferObject.h" // the accumulation framebuffer
#include "vtkOpenGLQuadHelper.h"        // the composite's full-screen quad
#include "vtkOpenGLRenderWindow.h"      // state, shader cache
#include "vtkOpenGLShaderCache.h"       // ReadyShaderProgram
#include "vtkOpenGLState.h"             // scoped savers
#include "vtkShaderProgram.h"           // uniforms
#include "vtkTextureObject.h"           // the targets
#include "vtkfxOpenGL.h"                // GL enums

#include <cfloat> // FLT_MAX

//------------------------------------------------------------------------------
vtkFXTranslucentTargets::~vtkFXTranslucentTargets()
{
  for (vtkTextureObject* texture :
    { this->Color, this->Weights, this->Depth, this->Highest, this->Lowest })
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
  delete this->Quad;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentTargets::Prepare(
  vtkOpenGLRenderWindow* window, int width, int height, Kind kind)
{
  if (!this->Color)
  {
    this->Color = vtkfx::NewFloatTexture(window, width, height, GL_RGBA32F, GL_RGBA, 4);
  }
  else if (width != this->Width || height != this->Height)
  {
    this->Color->Resize(width, height);
  }
  if (kind != ColorOnly && !this->Framebuffer)
  {
    this->Weights = vtkfx::NewFloatTexture(window, width, height, GL_R32F, GL_RED, 1);
    this->Depth = vtkTextureObject::New();
    this->Depth->SetContext(window);
    vtkfx::AllocateDepthLikeReadFramebuffer(this->Depth, width, height);
    this->Framebuffer = vtkOpenGLFramebufferObject::New();
    this->Framebuffer->SetContext(window);
    vtkOpenGLState* state = window->GetState();
    state->PushFramebufferBindings();
    this->Framebuffer->Bind();
    this->Framebuffer->AddDepthAttachment(this->Depth);
    this->Framebuffer->AddColorAttachment(0, this->Color);
    this->Framebuffer->AddColorAttachment(1, this->Weights);
    state->PopFramebufferBindings();
  }
  else if (this->Framebuffer && (width != this->Width || height != this->Height))
  {
    this->Weights->Resize(width, height);
    this->Depth->Resize(width, height);
    for (vtkTextureObject* texture : { this->Highest, this->Lowest })
    {
      if (texture)
      {
        texture->Resize(width, height);
      }
    }
  }
  this->DrawRange = kind == AccumulationWithRange;
  if (this->DrawRange && !this->Highest)
  {
    this->Highest = vtkfx::NewFloatTexture(window, width, height, GL_RGBA32F, GL_RGBA, 4);
    this->Lowest = vtkfx::NewFloatTexture(window, width, height, GL_RGBA32F, GL_RGBA, 4);
    vtkOpenGLState* state = window->GetState();
    state->PushFramebufferBindings();
    this->Framebuffer->Bind();
    this->Framebuffer->AddColorAttachment(2, this->Highest);
    this->Framebuffer->AddColorAttachment(3, this->Lowest);
    state->PopFramebufferBindings();
  }
  this->Width = width;
  this->Height = height;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentTargets::BeginAccumulation(vtkOpenGLRenderWindow* window, int x0, int y0)
{
  this->BeginAccumulation(window, x0, y0, nullptr);
}

//------------------------------------------------------------------------------
void vtkFXTranslucentTargets::BeginAccumulation(
  vtkOpenGLRenderWindow* window, int x0, int y0, const int rect[4])
{
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  this->Framebuffer->ActivateDrawBuffers(this->DrawRange ? 4 : 2);
  state->vtkglViewport(0, 0, this->Width, this->Height);
  const int all[4] = { 0, 0, this->Width, this->Height };
  if (rect)
  {
    state->vtkglScissor(rect[0], rect[1], rect[2], rect[3]);
    state->vtkglEnable(GL_SCISSOR_TEST);
  }
  else
  {
    rect = all;
    state->vtkglDisable(GL_SCISSOR_TEST); // a renderer's tile is not where the targets are
  }
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0); // revealage starts at 1, sums at 0
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (this->DrawRange)
  {
    // maxima start below every colour; GL 4.0's per-buffer blend equation
    // (the colour and weight targets keep the caller's)
    const float lowest[4] = { -FLT_MAX, -FLT_MAX, -FLT_MAX, -FLT_MAX };
    glClearBufferfv(GL_COLOR, 2, lowest);
    glClearBufferfv(GL_COLOR, 3, lowest);
    glBlendEquationi(2, GL_MAX);
    glBlendEquationi(3, GL_MAX);
  }
  // the opaque depth, so that hidden translucent fragments are rejected
  state->vtkglBlitFramebuffer(x0 + rect[0], y0 + rect[1], x0 + rect[0] + rect[2],
    y0 + rect[1] + rect[3], rect[0], rect[1], rect[0] + rect[2], rect[1] + rect[3],
    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  this->Framebuffer->Bind();
}

//------------------------------------------------------------------------------
void vtkFXTranslucentTargets::EndAccumulation(vtkOpenGLRenderWindow* window)
{
  if (this->DrawRange)
  {
    glBlendEquationi(2, GL_FUNC_ADD); // VTK's state cache knows only one equation, this one
    glBlendEquationi(3, GL_FUNC_ADD);
  }
  window->GetState()->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkFXTranslucentTargets::Composite(
  vtkOpenGLRenderWindow* window, const char* fragmentShader, int x0, int y0)
{
  if (this->Quad && this->QuadShader != fragmentShader)
  {
    delete this->Quad;
    this->Quad = nullptr;
  }
  if (!this->Quad)
  {
    this->Quad = new vtkOpenGLQuadHelper(window, nullptr, fragmentShader, "");
    this->QuadShader = fragmentShader;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (!this->Quad->Program)
  {
    return; // the cache reported the compile error
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunction(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglViewport(x0, y0, this->Width, this->Height);
  state->vtkglDisable(GL_SCISSOR_TEST); // the viewport is the area
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDepthFunc(GL_ALWAYS); // over everything drawn: the layers were depth-tested
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->Color->Activate();
  this->Quad->Program->SetUniformi("accumulation", this->Color->GetTextureUnit());
  if (this->Weights)
  {
    this->Weights->Activate();
    this->Quad->Program->SetUniformi("weights", this->Weights->GetTextureUnit());
  }
  this->Quad->Render();
  if (this->Weights)
  {
    this->Weights->Deactivate();
  }
  this->Color->Deactivate();
}

//------------------------------------------------------------------------------
void vtkFXTranslucentTargets::Release(vtkWindow* window)
{
  for (vtkTextureObject** texture :
    { &this->Color, &this->Weights, &this->Depth, &this->Highest, &this->Lowest })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(window);
      (*texture)->Delete();
      *texture = nullptr;
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer->Delete();
    this->Framebuffer = nullptr;
  }
  delete this->Quad; // its program belongs to the window's shader cache
  this->Quad = nullptr;
  this->Width = this->Height = 0;
}
