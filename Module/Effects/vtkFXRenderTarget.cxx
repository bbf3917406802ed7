#include "vtkFXRenderTarget.h"

#include "vtkOpenGLFramebufferObject.h" // a framebuffer's size
#include "vtkOpenGLRenderWindow.h"      // the textures' context
#include "vtkOpenGLState.h"             // framebuffer bindings
#include "vtkRenderState.h"             // the framebuffer drawn into
#include "vtkRenderer.h"                // the renderer's tile
#include "vtkTextureObject.h"           // AllocateDepth
#include "vtkfxOpenGL.h"                // framebuffer queries

namespace vtkfx
{
void GetTargetArea(const vtkRenderState* s, int& width, int& height, int& x0, int& y0)
{
  if (auto* framebuffer = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
  {
    framebuffer->GetLastSize(width, height);
    x0 = y0 = 0;
    return;
  }
  s->GetRenderer()->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
}

vtkTextureObject* NewFloatTexture(vtkOpenGLRenderWindow* window, int width, int height,
  int internalFormat, int format, int components)
{
  vtkTextureObject* texture = vtkTextureObject::New();
  texture->SetContext(window);
  texture->SetInternalFormat(internalFormat);
  texture->SetFormat(format);
  texture->SetDataType(GL_FLOAT);
  texture->Allocate2D(width, height, components, VTK_FLOAT);
  return texture;
}

void AllocateDepthLikeReadFramebuffer(vtkTextureObject* texture, int width, int height)
{
  GLint readBinding = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readBinding);
  const GLenum depthAttachment = readBinding ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint componentType = GL_UNSIGNED_NORMALIZED, depthBits = 24, stencilBits = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depthAttachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, depthAttachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER,
    readBinding ? GL_STENCIL_ATTACHMENT : GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
    &stencilBits);
  while (glGetError() != GL_NO_ERROR)
  {
    // an attachment that is not there: keep the defaults
  }
  if (componentType == GL_FLOAT)
  {
    texture->AllocateDepth(width, height, vtkTextureObject::Float32);
  }
  else if (stencilBits > 0)
  {
    texture->AllocateDepthStencil(width, height);
  }
  else
  {
    texture->AllocateDepth(
      width, height, depthBits == 32 ? vtkTextureObject::Fixed32 : vtkTextureObject::Fixed24);
  }
}

vtkOpenGLFramebufferObject* NewFramebuffer(
  vtkOpenGLRenderWindow* window, vtkTextureObject* color, vtkTextureObject* depth)
{
  vtkOpenGLFramebufferObject* framebuffer = vtkOpenGLFramebufferObject::New();
  framebuffer->SetContext(window);
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  framebuffer->Bind();
  if (color)
  {
    framebuffer->AddColorAttachment(0, color);
  }
  if (depth)
  {
    framebuffer->AddDepthAttachment(depth);
  }
  state->PopFramebufferBindings();
  return framebuffer;
}

unsigned int MakeComputeProgram(const std::string& source, std::string& log)
{
  const std::string text = "#version 430 core\n" + source;
  const char* lines = text.c_str();
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(shader, 1, &lines, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    char message[4096] = { 0 };
    glGetShaderInfoLog(shader, sizeof(message), nullptr, message);
    log = message;
    glDeleteShader(shader);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glDeleteShader(shader);
  return program;
}
}
