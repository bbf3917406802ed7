/**
 * @class   vtkFXLightModel
 * @brief   Emits the GLSL that lights a surface point with VTK's lights, for
 *          every vtkfx effect that lights anything.
 *
 * VTK 9.1's fragment shader holds one of three light models (the context's
 * LightComplexity: 1 the headlight only, 2 directional lights, 3 positional
 * and spot lights too) for Context::NumberOfLights lights, with uniforms
 * lightColor<i>, lightDirectionVC<i>, lightPositionVC<i>, lightAttenuation<i>,
 * lightConeAngle<i>, lightExponent<i> and lightPositional<i>, which VTK sets on
 * every draw. This class writes the code that reads them, so that every
 * effect uses the same model and the same names: the light's direction and
 * attenuation at a point (LightVector), Phong's diffuse and specular terms
 * summed over all lights (AddLightTerms), and the uniform declarations a
 * vertex shader needs to do the same per vertex (VertexUniforms). The GLSL
 * functions are in glsl/vtkFXLightFunctions.glsl; each call adds them to the
 * code it is for.
 *
 * Not a vtkObject: static helpers used while an effect fills its
 * vtkFXShaderCode.
 *
 * @sa vtkFXShaderCode vtkFXToonEffect vtkFXTwoSidedLightingEffect vtkFXCutawayEffect
 */
#ifndef vtkFXLightModel_h
#define vtkFXLightModel_h

#include "vtkFXShaderCode.h"    // the code and its context
#include "vtkfxEffectsModule.h" // for the export macro

#include <string> // generated code

class vtkLight;
class vtkRenderer;

class VTKFXEFFECTS_EXPORT vtkFXLightModel
{
public:
  /// Whether VTK lights this draw at all (a light model and at least one light).
  static bool IsLit(const vtkFXShaderCode::Context& context);

  /**
   * GLSL statements declaring `vec3 <L>` (the unit direction from the surface
   * point to light i) and `float <a>` (the light's attenuation there) for the
   * point of view-space position `position` and unit normal `normal` (GLSL
   * expressions): the headlight along the view axis, directional lights, or
   * positional lights with VTK's attenuation and spot cone.
   */
  static std::string LightVector(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code,
    int i, const std::string& normal, const std::string& position, const std::string& L,
    const std::string& a);

  /**
   * GLSL statements adding every light's diffuse and specular factors (its
   * colour times Phong's terms, VTK's model) at a point of unit normal `N`,
   * unit direction to the viewer `V` and view-space position `P` to the vec3
   * variables `diffuse` and `specular`, with the exponent `shininess` (GLSL
   * expressions and names). With `specularWeight`, a GLSL expression of the
   * light's unit direction `L` and the unit half vector `H` between it and V
   * (e.g. a Fresnel factor of dot(H, V)), each light's specular factor is
   * multiplied by it.
   */
  static std::string AddLightTerms(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code,
    const std::string& N, const std::string& V, const std::string& P, const std::string& shininess,
    const std::string& diffuse, const std::string& specular,
    const std::string& specularWeight = std::string());

  /**
   * GLSL statements running `statements` once for every light, with `vec3 L`
   * (the unit direction from the point to the light), `float a` (the light's
   * attenuation there, cone included) and `vec3 C` (its colour) declared, for
   * the point of unit normal `N` and view-space position `P` (GLSL
   * expressions). VTK's headlight: L = +z, a = 1. For terms Phong's model does
   * not have (translucency, other reflectance models).
   */
  static std::string ForEachLight(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code,
    const std::string& N, const std::string& P, const std::string& statements);

  /**
   * The declarations of VTK's light uniforms that the fragment shader has,
   * for a vertex shader that lights vertices (VTK declares them in the
   * fragment shader only).
   */
  static std::string VertexUniforms(const vtkFXShaderCode::Context& context);

  /**
   * The key light of `renderer`: the index, in VTK's numbering of its light
   * uniforms (lightColor0, lightColor1, ...: the switched-on lights in the
   * renderer's order), of the brightest light, by intensity times the mean
   * of its diffuse colour; the first of equals; 0 without lights. For effects
   * that follow one light (toon's bands): under a light kit (ParaView's
   * default) VTK lists a dim headlight first and the key light after it.
   */
  static int KeyLight(vtkRenderer* renderer);

  /// The index of `light` in VTK's numbering of `renderer`'s light uniforms
  /// (as KeyLight's), or -1 where it is not a switched-on light of it.
  static int UniformIndex(vtkRenderer* renderer, vtkLight* light);

  /// The switched-on light of `renderer` whose uniforms have index `index`
  /// (KeyLight's numbering), or null.
  static vtkLight* LightOfUniform(vtkRenderer* renderer, int index);

  /**
   * GLSL for an effect's FragmentPostLight that draws VTK's Phong lighting
   * again, every light's colour times Context::LightFactors (a shadow, a
   * cookie), over VTK's: once per shader however many such effects the
   * actor has (a preprocessor guard), since the factors of all of them are
   * in every light's colour. Sets RequireSeenNormal and RequireView.
   */
  static std::string RedrawPhong(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code);
};

#endif
