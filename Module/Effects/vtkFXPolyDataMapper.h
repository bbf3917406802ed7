/**
 * @class   vtkFXPolyDataMapper
 * @brief   A polydata mapper that carries its own vtkfx effects.
 *
 * For pipelines built around a vtkfx mapper rather than an existing actor:
 *
 * @code
 * vtkNew<vtkFXPolyDataMapper> mapper;
 * mapper->SetInputConnection(source->GetOutputPort());
 * mapper->GetEffects()->AddEffect(silhouette);
 * @endcode
 *
 * A thin layer on vtkFXEffectStack, the primary mechanism: the mapper owns a
 * stack and calls its hooks from ReplaceShaderValues (before and after VTK's
 * own replacements), SetMapperShaderParameters and GetNeedToRebuildShaders,
 * so the effects follow the mapper to every actor that uses it. Its effects
 * run before those attached to the actor with vtkFXEffectStack::For.
 *
 * @sa vtkFXEffectStack vtkFXEffect vtkOpenGLPolyDataMapper
 */
#ifndef vtkFXPolyDataMapper_h
#define vtkFXPolyDataMapper_h

#include "vtkNew.h" // the stack
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkfxEffectsModule.h" // for the export macro

class vtkFXEffectStack;

class VTKFXEFFECTS_EXPORT vtkFXPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkFXPolyDataMapper* New();
  vtkTypeMacro(vtkFXPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mapper's effects, in composition order.
  vtkFXEffectStack* GetEffects();

protected:
  vtkFXPolyDataMapper();
  ~vtkFXPolyDataMapper() override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

private:
  vtkFXPolyDataMapper(const vtkFXPolyDataMapper&) = delete;
  void operator=(const vtkFXPolyDataMapper&) = delete;

  vtkFXEffectStack* Effects;
};

#endif
