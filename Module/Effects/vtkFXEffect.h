/**
 * @class   vtkFXEffect
 * @brief   Base class of vtkfx's per-actor effects.
 *
 * An effect is a small object with documented parameters that contributes
 * GLSL to an actor's shaders (GetShaderCode) and sets its uniforms on each
 * draw (SetUniforms). Attach it to an actor you already have:
 *
 * @code
 * vtkNew<vtkFXSilhouetteEffect> silhouette;
 * vtkFXEffectStack::For(actor)->AddEffect(silhouette);
 * @endcode
 *
 * Setters that change only uniform values call Modified() (vtkSetMacro and
 * its kin); setters that change the generated code (a mode) call
 * CodeModified(), most simply through vtkFXSetCodeMacro or
 * vtkFXSetCodeClampMacro: the first costs nothing at the next render, the
 * second one shader rebuild.
 * Uniform names must start with the context's prefix, so that two effects of
 * the same kind on one actor do not collide.
 *
 * @sa vtkFXEffectStack vtkFXShaderCode vtkFXPolyDataMapper
 */
#ifndef vtkFXEffect_h
#define vtkFXEffect_h

#include "vtkFXShaderCode.h" // GetShaderCode's argument
#include "vtkFXUniforms.h"   // the effect's uniform names
#include "vtkObject.h"
#include "vtkfxEffectsModule.h" // for the export macro

#include <string> // the uniform prefix

/**
 * A setter for a parameter that is in the generated code (a mode, a switch):
 * like vtkSetMacro and vtkSetClampMacro, but a change marks the code as
 * changed (vtkFXEffect::CodeModified), so the shader is rebuilt once.
 */
#define vtkFXSetCodeMacro(name, type)                                                              \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (this->name != _arg)                                                                        \
    {                                                                                              \
      this->name = _arg;                                                                           \
      this->CodeModified();                                                                        \
    }                                                                                              \
  }
#define vtkFXSetCodeClampMacro(name, type, min, max)                                               \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    const type clamped = _arg < (min) ? (min) : (_arg > (max) ? (max) : _arg);                     \
    if (this->name != clamped)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->CodeModified();                                                                        \
    }                                                                                              \
  }

class vtkActor;
class vtkImageData;
class vtkPolyData;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;

class VTKFXEFFECTS_EXPORT vtkFXEffect : public vtkObject
{
public:
  vtkTypeMacro(vtkFXEffect, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The effect's name in vtkfx-render and in error messages, e.g. "silhouette".
  virtual const char* GetEffectName() const = 0;

  ///@{
  /// An effect that is off contributes no code at all. Default: on.
  /// (Changing it changes the code: one rebuild.)
  vtkFXSetCodeMacro(Enabled, bool);
  vtkGetMacro(Enabled, bool);
  vtkBooleanMacro(Enabled, bool);
  ///@}

  /// The code this effect adds, for the shaders VTK generated in `context`.
  virtual void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) = 0;

  /// Sets this effect's uniforms (names start with `prefix`) on `program`
  /// for `actor`; called on every draw.
  virtual void SetUniforms(
    vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) = 0;

  /// Sets the uniforms that need the renderer drawing `actor` (its camera,
  /// its size), right after SetUniforms; names start with `prefix`. Default:
  /// none.
  virtual void SetRendererUniforms(
    vtkShaderProgram* program, const std::string& prefix, vtkActor* actor, vtkRenderer* renderer);

  /// Whether this effect needs a copy of every triangle drawn with `actor`
  /// (whose mapper draws `input`), emitted by a geometry shader the stack
  /// adds (see vtkFXShaderCode::Context::TriangleCopy). Default: no.
  virtual bool GetDrawsTriangleCopy(vtkActor* actor, vtkPolyData* input);

  /// Whether this effect measures path lengths along the view rays through
  /// the actor, so that the effects that remove fragments tell it what they
  /// remove (vtkFXShaderCode::Context::PathMeasurement). Default: no.
  virtual bool MeasuresPaths() const { return false; }

  ///@{
  /**
   * For an effect that MeasuresPaths, what vtkFXBodyThicknessPass asks of it
   * (the pass knows no effect by name): how the crossings of a ray are
   * combined (its resolve reads them so), Begin/EndMeasurement around the
   * draw that measures `actor` (its fragments then write their crossings to
   * output 0 and their count, front 1 and back 1024, to output 1),
   * SetMeasurement handing the resolved measurement to the draws that follow
   * (nullptr takes it back). Defaults: every crossing, nothing to do.
   */
  enum PathMeasurements
  {
    SummedBacklight = 0, ///< the light through the body, summed (the book's translucent body)
    TwoDepths = 1,       ///< the nearest entry and the farthest exit, kept by maximum
    EveryCrossing = 2    ///< every crossing's signed depth added: exact for any body
  };
  virtual int GetPathMeasurement() const { return EveryCrossing; }
  virtual void BeginMeasurement(vtkActor* actor);
  virtual void EndMeasurement() {}
  virtual void SetMeasurement(vtkActor* actor, vtkTextureObject* measurement);
  ///@}

  /**
   * For an effect that removes parts of the actor (a cutaway): GLSL for a
   * stage that measures along view rays and cannot discard (the resolve of
   * vtkFXBodyThicknessPass), with its uniforms' names starting with `prefix`
   * and `float <prefix>cutFraction(vec3 O, vec3 D)`, the fraction of the
   * segment O + t D, t in [0, 1], in view coordinates, that the effect
   * removes; any functions it needs guarded so that several effects' code
   * can follow each other. Its uniforms are set by SetUniforms and
   * SetRendererUniforms with the same prefix. Default: empty (removes
   * nothing of a ray).
   */
  virtual std::string GetCutFractionCode(const std::string& prefix) const;

  /// The name of the GLSL function this effect adds that gives the part of
  /// each light a point sees (a shadow), the same for every prefix, or null:
  /// it shadows nothing. Default: null.
  virtual const char* GetLightVisibilityFunction() const { return nullptr; }

  /// The name of the GLSL function `float f(int i, vec3 positionVC)` (or
  /// `vec3 f`) this effect adds, with uniform names starting with `prefix`,
  /// that multiplies light i's colour at a point (vtkFXShaderCode::Context::
  /// LightFactors), or empty: it shapes no light. Every active effect of an
  /// actor that has one shapes the lights of every effect on it (a shadow
  /// times a cookie). Default: GetLightVisibilityFunction.
  virtual std::string GetLightFactorFunction(const std::string& prefix) const;

  /// The GLSL (functions and the uniforms they read) that defines
  /// GetLightVisibilityFunction, for a fragment shader the stack does not
  /// compose (vtkFXSphereImpostorMapper's, whose lights it shadows), with
  /// its uniforms set by SetRendererUniforms with an empty prefix. Default:
  /// null.
  virtual const char* GetLightVisibilityCode() const { return nullptr; }

  /**
   * Makes `actor` ready for this effect before it joins the actor's stack,
   * as every front end does (vtkfx-render, Python, vtkfx-viewer): a
   * translucent body forces its actor translucent, brushed metal brushed
   * along the texture coordinates puts point tangents into the mesh. Returns
   * an empty string, or why the actor cannot take the effect (the actor is
   * then unchanged). Calling it again is harmless. Default: nothing to do.
   */
  virtual std::string PrepareActor(vtkActor* actor);

  ///@{
  /**
   * What the effect does to `actor` now, judged from its parameters and the
   * actor's bounds and transform, before each draw. An idle effect changes no
   * pixel of the actor: the stack leaves its code out for as long as it is
   * idle (the actor then draws at plain VTK's cost). An effect that hides the
   * actor removes every pixel of it: the actor is not rasterized. Both must be
   * certain, never a guess: when in doubt, the effect is active. Defaults:
   * never idle, never hiding.
   */
  virtual bool IsIdle(vtkActor* actor);
  virtual bool HidesActor(vtkActor* actor);
  /**
   * Why the effect is idle on `actor` when the reason is the actor's
   * configuration rather than the geometry (the lighting off for an effect
   * that shapes VTK's lighting): the stack warns once, naming the effect, the
   * actor and this reason, so that an effect never does nothing silently.
   * Empty (the default): idle by the model (a cutter that cuts nothing).
   */
  virtual std::string GetIdleReason(vtkActor* actor);
  ///@}

  ///@{
  /**
   * For an effect with cheaper variants of its code than the exact one (a
   * value computed per vertex and interpolated, on fine meshes): UsesDrawScale
   * says the stack should measure the actor's DrawScale before each draw and
   * ask ChooseVariant (default: no). ChooseVariant picks the code for this
   * draw within `tolerance`, the accuracy budget in colour units (vtkFXFrameReport):
   * the cheapest variant whose bound on what it changes in a pixel's colour,
   * against the effect's exact model, is within it; `now` is the current
   * choice (for a band in which the choice stays). The choice must hold
   * whatever the uniforms the effect reads are. GetShaderCode then finds
   * Choice::Variant in Context::Variant (0: the exact code). The stack records
   * every choice in the renderer's vtkFXFrameReport. Default: variant 0,
   * exact.
   */
  struct Choice
  {
    int Variant = 0;    ///< Context::Variant for GetShaderCode; 0: the exact code
    std::string Mode;   ///< the method, as the report names it ("fragment", "vertex", ...)
    std::string Reason; ///< why, in a few words
    double Bound = 0.0; ///< on the colour change against the exact model; HUGE_VAL: unknown
  };
  virtual bool UsesDrawScale() const { return false; }
  virtual Choice ChooseVariant(
    vtkActor* actor, const vtkFXShaderCode::DrawScale& scale, double tolerance, int now);
  ///@}

  /**
   * For an effect that reads images (the texture effects): sets the image its file parameter
   * `key` names (`map` for spherical-texture) from memory, as the front ends do for a
   * vtkImageData given instead of a file (Python's add_effect). Returns false where the effect
   * has no such parameter. Default: none.
   */
  virtual bool SetImageParameter(const char* key, vtkImageData* image);

  /// The last time the generated code changed (a mode, Enabled).
  vtkMTimeType GetCodeMTime() const { return this->CodeTime.GetMTime(); }

protected:
  vtkFXEffect();
  ~vtkFXEffect() override;

  /// Marks the code as changed (and the object as modified).
  void CodeModified();

  /**
   * ChooseVariant for an effect whose variant 1 computes per vertex what its
   * exact code (0, named `exact`) computes per pixel, with `bound` the bound
   * on the colour change per vertex: variant 1 where `vertexAsked` (its mode
   * is Vertex), else where the mesh has fewer than `finest` triangles a pixel
   * (1.25 times that once taken: beyond it per vertex is more work; infinite
   * where per vertex is never more work) and the bound is within
   * `tolerance`; the reasons `within`, `unknown` (an infinite bound) and
   * `over` name why.
   */
  static Choice ChoosePerVertex(bool vertexAsked, double bound, double tolerance,
    const vtkFXShaderCode::DrawScale& scale, int now, double finest, const char* exact,
    const char* within, const char* unknown, const char* over);

  /**
   * For a colour parameter's setter: sets `colour` to (r, g, b) and marks the
   * object modified if every component is finite and >= 0 (colours may
   * exceed 1: a bright light); otherwise a vtkErrorMacro naming the effect and
   * `parameter`, and the previous value is kept. Returns whether it was set.
   */
  bool SetColorParameter(const char* parameter, double colour[3], double r, double g, double b);

  /// The effect's uniforms: names made once per prefix (see vtkFXUniforms).
  vtkFXUniforms Uniforms;

  bool Enabled = true;

private:
  vtkFXEffect(const vtkFXEffect&) = delete;
  void operator=(const vtkFXEffect&) = delete;

  vtkTimeStamp CodeTime;
};

#endif
