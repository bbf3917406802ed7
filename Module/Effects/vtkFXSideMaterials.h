/**
 * @class   vtkFXSideMaterials
 * @brief   Front and back faces in their own materials, lit by VTK's
 *          lights: the shader code and uniforms that two-sided lighting and
 *          the cutaway's back style share.
 *
 * Not an effect: an effect that draws the back faces in another material
 * holds one (vtkFXTwoSidedLightingEffect does, and vtkFXCutawayEffect for
 * its BackProperty), so that neither effect holds the other. Its code sets
 * VTK's material variables (ambientColor, diffuseColor, opacity,
 * specularColor, specularPower) from the side before VTK's lighting, so
 * that effects after it see the side's material, and draws VTK's Phong
 * lighting again with them after it, per pixel (the normal as the side sees
 * it, chapter 14) or per vertex (both sides' terms interpolated, chapter
 * 12). Its fixed GLSL is glsl/vtkFXSideMaterialsTemplate.glsl.
 *
 * @sa vtkFXTwoSidedLightingEffect vtkFXCutawayEffect vtkFXLightModel
 */
#ifndef vtkFXSideMaterials_h
#define vtkFXSideMaterials_h

#include "vtkFXShaderCode.h"    // the code it adds
#include "vtkFXUniforms.h"      // its uniform names
#include "vtkfxEffectsModule.h" // for the export macro

#include <string> // names

class vtkActor;
class vtkProperty;
class vtkShaderProgram;

class VTKFXEFFECTS_EXPORT vtkFXSideMaterials
{
public:
  vtkFXSideMaterials();

  /// What the back faces of a scalar-coloured actor show.
  enum Colorings
  {
    ScalarColors = 0,        ///< the back shows the scalar colours too
    MaterialColors = 1,      ///< the back shows its material's colours
    ScalarsTimesMaterial = 2 ///< the scalar colours tinted by the back material's
  };
  /// "scalars", "material" or "tinted".
  static const char* GetColoringAsString(int coloring);
  /// The Colorings value GetColoringAsString names (anything else: ScalarColors).
  static int GetColoringFromString(const std::string& name);

  /**
   * Adds the code to `code`, its uniforms named with context.Prefix: per
   * vertex where `perVertex` and the actor is lit and has point normals,
   * else per pixel; `coloring` for a scalar-coloured actor. Unlit actors
   * get the side's colours unlit.
   */
  void GetShaderCode(
    const vtkFXShaderCode::Context& context, vtkFXShaderCode& code, bool perVertex, int coloring);

  /// Sets the uniforms under `prefix`: the front from the actor's property,
  /// the back from `back`, else the actor's BackfaceProperty, else its property.
  void SetUniforms(
    vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkProperty* back);

private:
  vtkFXUniforms Uniforms;
};

#endif
