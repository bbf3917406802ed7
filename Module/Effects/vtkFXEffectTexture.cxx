#include "vtkFXEffectTexture.h"

#include "vtkActor.h"           // its mapper, its renderer
#include "vtkCallbackCommand.h" // the renderer's EndEvent
#include "vtkDataArray.h"       // the scalars
#include "vtkFXDrawScale.h"     // the renderer drawing an actor
#include "vtkFieldData.h"       // the tangents' mark
#include "vtkFloatArray.h"      // the tangents
#include "vtkImageData.h"       // the image
#include "vtkIntArray.h"        // the tangents' mark
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h" // the context
#include "vtkOpenGLState.h"        // the unpack alignment
#include "vtkPointData.h"          // the scalars
#include "vtkPolyData.h"           // the texture coordinates
#include "vtkPolyDataMapper.h"     // MapDataArrayToVertexAttribute
#include "vtkPolyDataNormals.h"    // ... for the tangents
#include "vtkPolyDataTangents.h"   // tangents from texture coordinates
#include "vtkRenderer.h"           // its window
#include "vtkSmartPointer.h"       // the coordinates' copy
#include "vtkTexture.h"            // an image given as a texture
#include "vtkTextureObject.h"      // the GL texture
#include "vtkTriangleFilter.h"     // ... for the tangents
#include "vtkfxOpenGL.h"           // GL names

#include <cctype> // the setters' names

namespace vtkfx
{
namespace
{
// GL's internal format, format and type for an image of `components` (1-4) of VTK type
// `scalarType` (unsigned char, unsigned short or float), each kept in its precision
bool Formats(
  int scalarType, int components, unsigned int& internal, unsigned int& format, unsigned int& type)
{
  static const unsigned int formats[4] = { GL_RED, GL_RG, GL_RGB, GL_RGBA };
  static const unsigned int bytes[4] = { GL_R8, GL_RG8, GL_RGB8, GL_RGBA8 };
  static const unsigned int shorts[4] = { GL_R16, GL_RG16, GL_RGB16, GL_RGBA16 };
  static const unsigned int floats[4] = { GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F };
  if (components < 1 || components > 4)
  {
    return false;
  }
  format = formats[components - 1];
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      internal = bytes[components - 1];
      type = GL_UNSIGNED_BYTE;
      return true;
    case VTK_UNSIGNED_SHORT:
      internal = shorts[components - 1];
      type = GL_UNSIGNED_SHORT;
      return true;
    case VTK_FLOAT:
      internal = floats[components - 1];
      type = GL_FLOAT;
      return true;
    default:
      return false;
  }
}
}

//------------------------------------------------------------------------------
EffectTexture::EffectTexture() = default;

EffectTexture::~EffectTexture()
{
  this->Release();
  for (const Observer& o : this->Observers)
  {
    if (o.Renderer)
    {
      o.Renderer->RemoveObserver(o.Tag);
    }
  }
}

//------------------------------------------------------------------------------
void EffectTexture::SetImage(vtkImageData* image)
{
  this->Image = image;
  this->Texture = nullptr;
}

vtkImageData* EffectTexture::GetImage() const
{
  return this->Image;
}

vtkTexture* EffectTexture::GetTexture() const
{
  return this->Texture;
}

void EffectTexture::SetTexture(vtkTexture* texture)
{
  this->Texture = texture;
  this->Image = nullptr;
}

//------------------------------------------------------------------------------
vtkImageData* EffectTexture::CurrentImage()
{
  if (this->Texture)
  {
    if (this->Texture->GetNumberOfInputConnections(0) > 0)
    {
      this->Texture->GetInputAlgorithm()->Update();
    }
    return this->Texture->GetInput();
  }
  return this->Image;
}

//------------------------------------------------------------------------------
std::string EffectTexture::Problem()
{
  vtkImageData* image = this->CurrentImage();
  if (!image)
  {
    return this->Texture ? "the vtkTexture has no input image" : "no image";
  }
  const int* d = image->GetDimensions();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (d[0] < 1 || d[1] < 1 || !scalars || scalars->GetNumberOfTuples() < 1)
  {
    return "an empty image";
  }
  if (d[2] != 1)
  {
    return "a volume (" + std::to_string(d[2]) + " slices), not an image";
  }
  unsigned int internal = 0, format = 0, type = 0;
  if (!Formats(scalars->GetDataType(), scalars->GetNumberOfComponents(), internal, format, type))
  {
    return std::to_string(scalars->GetNumberOfComponents()) + " components of type " +
      scalars->GetDataTypeAsString() +
      " (vtkfx takes 1 to 4 of unsigned char, unsigned short or float)";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool EffectTexture::Upload(vtkImageData* image, const Sampling& sampling, std::string& error)
{
  const int* d = image->GetDimensions();
  this->MaximumSize = vtkTextureObject::GetMaximumTextureSize(this->Window);
  if (d[0] > this->MaximumSize || d[1] > this->MaximumSize)
  {
    error = "the image is " + std::to_string(d[0]) + " x " + std::to_string(d[1]) +
      " pixels, more than this GL's texture limit of " + std::to_string(this->MaximumSize) +
      " a side (GL_MAX_TEXTURE_SIZE)";
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int components = scalars->GetNumberOfComponents();
  unsigned int internal = 0, format = 0, type = 0;
  Formats(scalars->GetDataType(), components, internal, format, type);
  if (!this->Object || this->Object->GetContext() != this->Window)
  {
    this->Release();
    this->Object = vtkSmartPointer<vtkTextureObject>::New();
    this->Object->SetContext(this->Window);
    this->ContextTime = this->Window->GetContextCreationTime();
  }
  vtkTextureObject* t = this->Object;
  t->SetInternalFormat(internal);
  t->SetFormat(format);
  t->SetDataType(type);
  t->SetWrapS(sampling.WrapS);
  t->SetWrapT(sampling.WrapT);
  t->SetMagnificationFilter(vtkTextureObject::Linear);
  t->SetMinificationFilter(
    sampling.Mipmaps ? vtkTextureObject::LinearMipmapLinear : vtkTextureObject::Linear);
  // every level down to 1 x 1 (vtkTextureObject's default, 0, reads the full image alone)
  int levels = 0;
  for (int side = std::max(d[0], d[1]); side > 1; side /= 2)
  {
    ++levels;
  }
  t->SetBaseLevel(0);
  t->SetMaxLevel(sampling.Mipmaps ? levels : 0);
  if (!t->Create2DFromRaw(
        d[0], d[1], components, scalars->GetDataType(), scalars->GetVoidPointer(0)))
  {
    error = "the texture could not be made";
    return false;
  }
  t->Activate();
  // grey (and alpha) images read as grey colours: the swizzle of GL 3.3
  if (components <= 2)
  {
    const GLint swizzle[4] = { GL_RED, GL_RED, GL_RED, components == 2 ? GL_GREEN : GL_ONE };
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  }
  if (sampling.Mipmaps)
  {
    glGenerateMipmap(GL_TEXTURE_2D);
  }
  t->Deactivate();
  this->UploadedImage = image;
  this->UploadedTime = std::max(image->GetMTime(), scalars->GetMTime());
  this->Uploaded = sampling;
  return true;
}

//------------------------------------------------------------------------------
int EffectTexture::Bind(vtkRenderer* renderer, const Sampling& sampling, std::string& error)
{
  auto* window =
    vtkOpenGLRenderWindow::SafeDownCast(renderer ? renderer->GetRenderWindow() : nullptr);
  error = this->Problem();
  if (!window || !error.empty())
  {
    error = window ? error : "no OpenGL window";
    return -1;
  }
  vtkImageData* image = this->CurrentImage();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (this->Object && window == this->Window &&
    window->GetContextCreationTime() > this->ContextTime)
  {
    // the context that held the texture is gone (the window finalized and made again): its
    // name means nothing here, or another texture, so it is forgotten, not deleted
    this->Object->AssignToExistingTexture(0, GL_TEXTURE_2D);
    this->Object = nullptr;
    this->Bound = false;
  }
  const bool changed = window != this->Window || !this->Object || image != this->UploadedImage ||
    std::max(image->GetMTime(), scalars->GetMTime()) > this->UploadedTime ||
    sampling.WrapS != this->Uploaded.WrapS || sampling.WrapT != this->Uploaded.WrapT ||
    sampling.Mipmaps != this->Uploaded.Mipmaps;
  if (changed)
  {
    this->Unbind();
    if (window != this->Window)
    {
      this->Release();
      this->Window = window;
    }
    if (!this->Upload(image, sampling, error))
    {
      this->UploadedImage = nullptr;
      return -1;
    }
  }
  // held for the frame: freed when the renderer ends it
  bool observed = false;
  for (const Observer& o : this->Observers)
  {
    observed = observed || o.Renderer == renderer;
  }
  if (!observed)
  {
    vtkNew<vtkCallbackCommand> end;
    end->SetClientData(this);
    end->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<EffectTexture*>(self)->Unbind();
    });
    this->Observers.push_back({ renderer, renderer->AddObserver(vtkCommand::EndEvent, end) });
  }
  this->Object->Activate();
  this->Bound = true;
  const int unit = this->Object->GetTextureUnit();
  if (unit < 0)
  {
    error = "no texture unit is free";
  }
  return unit;
}

//------------------------------------------------------------------------------
void EffectTexture::Unbind()
{
  if (this->Bound && this->Object && this->Window)
  {
    this->Object->Deactivate();
  }
  this->Bound = false;
}

//------------------------------------------------------------------------------
void EffectTexture::Release()
{
  this->Unbind();
  if (this->Object && this->Window)
  {
    this->Window->MakeCurrent();
    this->Object->ReleaseGraphicsResources(this->Window);
  }
  this->Object = nullptr;
  this->UploadedImage = nullptr;
}

//------------------------------------------------------------------------------
std::string EffectTexture::IdleReason(vtkActor* actor, const char* effect, const char* key)
{
  const std::string problem = this->Problem();
  if (!problem.empty())
  {
    // the setters: SetImage / SetTexture for a map, SetNightImage / ... for another key
    std::string name = key;
    name = name == "map"
      ? ""
      : std::string(1, static_cast<char>(std::toupper(name[0]))) + name.substr(1);
    return problem == "no image" ? "it has no " + std::string(key) + " (" + key + "=FILE, or Set" +
        name + "Image / Set" + name + "Texture)"
                                 : "its " + std::string(key) + " is unusable: " + problem;
  }
  vtkImageData* image = this->CurrentImage();
  // GL's limit, before the first draw in the window that draws the actor
  vtkRenderer* renderer = RendererDrawing(actor);
  auto* window =
    vtkOpenGLRenderWindow::SafeDownCast(renderer ? renderer->GetRenderWindow() : nullptr);
  if (window && window->GetContextCreationTime() > 0) // a context to ask
  {
    const int limit = vtkTextureObject::GetMaximumTextureSize(window);
    const int* d = image->GetDimensions();
    if (limit > 0 && (d[0] > limit || d[1] > limit))
    {
      this->Refuse("its " + std::string(key) + " is " + std::to_string(d[0]) + " x " +
          std::to_string(d[1]) + " pixels, more than this GL's texture limit of " +
          std::to_string(limit) + " a side (GL_MAX_TEXTURE_SIZE)",
        actor, effect);
      return this->Refusal;
    }
  }
  if (!this->Refusal.empty() && image->GetMTime() <= this->RefusedTime)
  {
    return this->Refusal;
  }
  return std::string();
}

void EffectTexture::Refuse(const std::string& error, vtkActor* actor, const char* effect)
{
  vtkImageData* image = this->CurrentImage();
  if (this->Refusal != error)
  {
    this->Refusal = error;
    if (actor)
    {
      vtkErrorWithObjectMacro(
        actor, << effect << " on " << actor->GetClassName() << " (" << actor << "): " << error);
    }
    else
    {
      vtkGenericWarningMacro(<< effect << ": " << error);
    }
  }
  this->RefusedTime = image ? image->GetMTime() : 0;
}

//------------------------------------------------------------------------------
std::string MapTextureCoordinates(vtkActor* actor, const char* array, const char* attribute)
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor ? actor->GetMapper() : nullptr);
  if (!mapper)
  {
    return "the actor has no polydata mapper";
  }
  mapper->Update();
  vtkPolyData* mesh = mapper->GetInput();
  vtkDataArray* tcoords = mesh ? mesh->GetPointData()->GetTCoords() : nullptr;
  if (!tcoords)
  {
    return "the mesh has no point texture coordinates";
  }
  vtkPointData* points = mesh->GetPointData();
  vtkDataArray* copy = points->GetArray(array);
  if (!copy || copy->GetNumberOfTuples() != tcoords->GetNumberOfTuples() ||
    copy->GetMTime() < tcoords->GetMTime())
  {
    vtkSmartPointer<vtkDataArray> made = vtk::TakeSmartPointer(tcoords->NewInstance());
    made->DeepCopy(tcoords);
    made->SetName(array);
    points->AddArray(made);
  }
  mapper->MapDataArrayToVertexAttribute(
    attribute, array, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  return std::string();
}

std::string AddTangentsFromTextureCoordinates(vtkActor* actor)
{
  const char* const marker = "vtkfx tangents from texture coordinates";
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor ? actor->GetMapper() : nullptr);
  if (!mapper)
  {
    return "the actor has no polydata mapper";
  }
  mapper->Update();
  vtkPolyData* input = mapper->GetInput();
  if (input && input->GetFieldData()->GetAbstractArray(marker))
  {
    return std::string(); // done before (the viewer switches effects on and off)
  }
  if (!input || !input->GetPointData()->GetTCoords())
  {
    return "the mesh has no point texture coordinates";
  }
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  vtkNew<vtkPolyDataNormals> normals; // vtkPolyDataTangents needs them
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOff();
  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputConnection(
    input->GetPointData()->GetNormals() ? triangles->GetOutputPort() : normals->GetOutputPort());
  tangents->Update();
  vtkDataArray* computed = tangents->GetOutput()->GetPointData()->GetTangents();
  if (!computed)
  {
    return "no tangents from the texture coordinates (vtkPolyDataTangents)";
  }
  auto withTangents = vtkSmartPointer<vtkPolyData>::New();
  withTangents->ShallowCopy(tangents->GetOutput());
  vtkNew<vtkFloatArray> floats; // what VTK 9.1's mapper sends as tangentMC
  floats->DeepCopy(computed);
  floats->SetName("Tangents");
  withTangents->GetPointData()->SetTangents(floats);
  vtkNew<vtkIntArray> done;
  done->SetName(marker);
  withTangents->GetFieldData()->AddArray(done);
  mapper->SetInputData(withTangents);
  return std::string();
}
}
