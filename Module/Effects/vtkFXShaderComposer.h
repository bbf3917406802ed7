// The shader composer: merges the GLSL of an actor's effects into the shaders
// VTK generated for it, in named stages. Private to vtkfx::Effects:
// vtkFXEffectStack owns the effects, the caches and the messages, and calls
// it from the mappers' hooks.
//   0. InsertTags, before VTK's replacements: private tags beside VTK's, and
//      the stack's geometry shader where an effect copies triangles;
//   1-7. Compose, after them: ReadVTKShaders (the one place that reads VTK's
//      text), CollectCode (each effect's vtkFXShaderCode, prefixed), Plan-
//      SharedValues (the shared values asked for, computed once), EmitVertex,
//      EmitFragment, EmitGeometry, FillTags;
//   8. TestCompile, the trial compile of a new configuration.
#ifndef vtkFXShaderComposer_h
#define vtkFXShaderComposer_h

#include <cstddef> // size_t
#include <string>  // sources
#include <vector>  // effects

class vtkAbstractMapper;
class vtkFXEffect;
class vtkProp;

namespace vtkfx
{
class ShaderComposer
{
public:
  /// The VTK whose generated shaders Compose was written for.
  static const char* WrittenForVTK();

  /// Stage 0, before VTK's replacements. False where the templates lack
  /// VTK's tags (a vtkShaderProperty replaced them whole): then nothing of
  /// vtkfx is left in them.
  static bool InsertTags(const std::vector<vtkFXEffect*>& effects, std::string& vs, std::string& gs,
    std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop);

  /// Gives the vertex template of vtkGlyph3DMapper's instances (VTK 9.1 to
  /// 9.3's vtkGlyph3DVS, which lacks the polydata template's custom tags)
  /// VTK's //VTK::CustomUniforms::Dec and //VTK::CustomEnd::Impl, where the
  /// polydata template has them: after the declarations and at the end of
  /// main. Before VTK's replacements; other templates are left as they are.
  static void CompleteGlyphTemplate(std::string& vs);

  /// The vertex shader's model-space position after VTK's replacements: a
  /// glyph instance's `vertex` (GCMCMatrix * vertexMC: the actor's model
  /// coordinates) or the polydata mapper's `vertexMC`.
  static const char* ModelPosition(const std::string& vs);

  /// The uniform prefix of the i-th active effect ("vtkfx0_", ...).
  static const std::string& Prefix(size_t i);

  /// Whether stage 0 left its tags in the fragment shader.
  static bool HasTags(const std::string& fs);

  /// Removes every private tag (and the stack's own geometry shader).
  static void RemoveAllTags(std::string& vs, std::string& gs, std::string& fs);

  struct Composed
  {
    enum Outcomes
    {
      Merged,     ///< VS, GS, FS hold the merged shaders (not compiled yet)
      Unreadable, ///< VTK's shaders are not what ReadVTKShaders reads: Problem says why
      Hidden      ///< an effect removes all of the actor: VS, GS, FS draw nothing
    };
    int Outcome = Merged;
    std::string Problem;
    std::string Names; ///< the effects, for messages
    /// The effects need V alone, so the stack may take it from the pixel.
    bool ViewFromPixelPossible = false;
    std::string VS, GS, FS;
  };

  /// Stages 1 to 7, after VTK's replacements, for the active `effects`
  /// (`variants`: the code variant each chose, vtkFXEffect::ChooseVariant; `viewFromPixel`: whether V
  /// from the pixel pays for the actor now).
  static Composed Compose(const std::vector<vtkFXEffect*>& effects,
    const std::vector<int>& variants, bool viewFromPixel, const std::string& vs,
    const std::string& gs, const std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop);

  /// Stage 8: compiles the sources as the shader cache will hand them to the
  /// driver; on failure the stage ("vertex", "geometry", "fragment") and log.
  static bool TestCompile(const std::string& vs, const std::string& gs, const std::string& fs,
    std::string& stage, std::string& log);
};
}

#endif
