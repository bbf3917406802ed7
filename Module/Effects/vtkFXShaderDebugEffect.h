/**
 * @class   vtkFXShaderDebugEffect
 * @brief   Draws one quantity of the shader as a colour: the false-colour
 *          images of book chapter 4, for finding flipped normals, bad texture
 *          coordinates and wrong transforms in a VTK scene.
 *
 * Chapter 4 ("Debugging of Shaders") of the Wikibook "GLSL Programming/Unity":
 * a value is made visible by writing it to the fragment colour, mapped into
 * [0, 1] where it lies elsewhere (a unit vector v as (v + 1) / 2). The effect
 * replaces the actor's lit colour by one of (Show):
 * - Normal (default): the surface normal in world coordinates as the mesh
 *   gives it, (N + 1) / 2: the outward normal on both sides of a face (VTK's
 *   flip on back faces undone), so a patch whose normals point inwards shows
 *   the opposite colour to its neighbours. A sphere seen along -z shows
 *   (0.5, 0.5, 1) at its centre. Without point normals (or with flat
 *   interpolation) the face normal of the winding. Black, which no unit
 *   vector maps to, where the normal is zero, infinite or NaN;
 * - Position: the world position over the actor's bounds,
 *   (x - min) / (max - min) per axis (0.5 along an axis the bounds are flat
 *   in);
 * - View: the unit direction from the surface to the eye in world
 *   coordinates, (V + 1) / 2 (one colour under parallel projection);
 * - TextureCoordinates: (u, v, 0) of the mesh's point texture coordinates
 *   (the book's gl_MultiTexCoord0). VTK 9.1 sends texture coordinates to the
 *   GPU only when the actor has a texture, so PrepareActor maps them to a
 *   vertex attribute of the effect's own (vtkPolyDataMapper::
 *   MapDataArrayToVertexAttribute); every front end calls it. A mesh without
 *   them is refused there, and drawn black with one error if the effect is
 *   added without PrepareActor;
 * - Depth: the window depth gl_FragCoord.z as grey (0 at the near plane, 1 at
 *   the far one);
 * - Side: the book's gl_FrontFacing, whatever the actor's transform: the
 *   mesh's front faces green (0, 1, 0), its back faces red (1, 0, 0).
 *
 * The colour is written unlit and unclamped; the opacity stays the actor's,
 * so a translucent actor blends as before (read values on opaque actors). The
 * effect decides the colour: it runs after VTK's lighting and replaces it, so
 * it belongs last in a stack. Never idle.
 *
 * @sa vtkFXEffect vtkFXEffectStack
 */
#ifndef vtkFXShaderDebugEffect_h
#define vtkFXShaderDebugEffect_h

#include "vtkFXEffect.h"
#include "vtkfxEffectsModule.h" // for the export macro

class VTKFXEFFECTS_EXPORT vtkFXShaderDebugEffect : public vtkFXEffect
{
public:
  static vtkFXShaderDebugEffect* New();
  vtkTypeMacro(vtkFXShaderDebugEffect, vtkFXEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectName() const override { return "shader-debug"; }

  enum Quantities
  {
    Normal = 0,             ///< (N + 1) / 2, world space, as the mesh gives it
    Position = 1,           ///< (x - min) / (max - min) over the actor's bounds
    View = 2,               ///< (V + 1) / 2, the direction to the eye, world space
    TextureCoordinates = 3, ///< (u, v, 0)
    Depth = 4,              ///< the window depth as grey
    Side = 5                ///< front faces green, back faces red
  };

  ///@{
  /// The quantity drawn. Default: Normal. Changing it rebuilds the shader once.
  vtkFXSetCodeClampMacro(Show, int, Normal, Side);
  vtkGetMacro(Show, int);
  void SetShowToNormal() { this->SetShow(Normal); }
  void SetShowToPosition() { this->SetShow(Position); }
  void SetShowToView() { this->SetShow(View); }
  void SetShowToTextureCoordinates() { this->SetShow(TextureCoordinates); }
  void SetShowToDepth() { this->SetShow(Depth); }
  void SetShowToSide() { this->SetShow(Side); }
  /// "normal", "position", "view", "texcoord", "depth", "side" (vtkfx-render's names).
  static const char* GetShowAsString(int show);
  ///@}

  ///@{
  /// The vertex attribute the texture coordinates are mapped to, and the point
  /// array (a copy of the mesh's texture coordinates) it reads.
  static const char* GetTextureCoordinatesAttribute() { return "vtkfxDebugTCoordMC"; }
  static const char* GetTextureCoordinatesArray() { return "vtkfx shader-debug tcoords"; }
  ///@}

  void GetShaderCode(const vtkFXShaderCode::Context& context, vtkFXShaderCode& code) override;
  void SetUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor) override;
  void SetRendererUniforms(vtkShaderProgram* program, const std::string& prefix, vtkActor* actor,
    vtkRenderer* renderer) override;
  /// With Show TextureCoordinates: maps the mesh's point texture coordinates
  /// to the effect's vertex attribute (an unnamed array is named "TCoords":
  /// the mapping goes by name); refuses an actor without a polydata mapper or
  /// a mesh without point texture coordinates. Call it again after the mesh
  /// is made anew (front ends do on every change).
  std::string PrepareActor(vtkActor* actor) override;

protected:
  vtkFXShaderDebugEffect();
  ~vtkFXShaderDebugEffect() override;

  int Show = Normal;

private:
  vtkFXShaderDebugEffect(const vtkFXShaderDebugEffect&) = delete;
  void operator=(const vtkFXShaderDebugEffect&) = delete;

  bool ReportedMissingCoordinates = false;
};

#endif
