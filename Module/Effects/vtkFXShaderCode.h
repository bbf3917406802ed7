/**
 * @class   vtkFXShaderCode
 * @brief   The GLSL one effect contributes to an actor's shaders, by insertion
 *          point, and what VTK's generated shaders already hold.
 *
 * vtkFXEffectStack asks each effect for its code in composition order and
 * merges it: declarations first, then the code of each point in order. The
 * stack also provides, once for all effects, the values effects commonly
 * need; an effect asks for them (the Require flags) and only what some
 * effect asked for is emitted. In the fragment shader:
 * - RequireNormal: `vec3 vtkfxN`, the unit view-space normal (bool
 *   `vtkfxHasN` false where the normal is zero, infinite or NaN), and
 *   `vtkfxNRaw` before normalization;
 * - RequireView: `vec3 vtkfxV`, the unit direction to the viewer in view
 *   space (`vtkfxHasV`, `vtkfxVRaw`), and Context::PositionVC. Where no
 *   effect's code names Context::PositionVC, the stack may compute V from
 *   the pixel instead of interpolating the position (vtkFXEffectStack::
 *   SetViewVectorSource): an effect that reads the position must write it
 *   as Context::PositionVC gives it;
 * - RequireSide: `bool vtkfxFront`, true on the mesh's front faces whatever
 *   the actor's transform (a mirroring transform reverses the winding on
 *   screen; the stack sets `uniform int vtkfxMirrored`), from the early code
 *   on;
 * - RequireSeenNormal (implies the three above): `vec3 vtkfxNSeen`, the unit
 *   normal turned towards the side that is seen (the mesh's normal on front
 *   faces, its reverse on back faces, a face normal towards the viewer), and
 *   vtkfxV where there is no usable normal;
 * - RequireViewport: `uniform vec2 vtkfxViewport`, the size in pixels of the
 *   viewport being drawn (at least 1 x 1), in every stage.
 * - RequireTangent: `vec3 vtkfxT`, the point tangent (Tangents array) in
 *   view space, interpolated, not normalized (zero without tangents).
 * With RequireVertexValues the vertex shader has vtkfxN, vtkfxHasN, vtkfxV,
 * vtkfxHasV and `vec4 vtkfxPosVC` for the vertex; with RequireModelFromView
 * it has `mat3 vtkfxMCFromVC`, the inverse of the linear part of VTK's
 * MCVCMatrix (model coordinates, with the mapper's shift and scale, from view
 * coordinates). Light code comes from vtkFXLightModel.
 *
 * Not a vtkObject: a plain value filled during a shader build.
 *
 * @sa vtkFXEffect vtkFXEffectStack vtkFXLightModel
 */
#ifndef vtkFXShaderCode_h
#define vtkFXShaderCode_h

#include "vtkfxEffectsModule.h" // for the export macro

#include <map>     // functions by name
#include <string>  // code
#include <utility> // template values
#include <vector>  // varyings

class VTKFXEFFECTS_EXPORT vtkFXShaderCode
{
public:
  /// What the shaders VTK generated for this draw already have.
  struct Context
  {
    std::string Prefix;          ///< unique per effect in the stack, e.g. "vtkfx0_"
    bool Lit = false;            ///< VTK's fragment shader computes lighting
    bool PointNormals = false;   ///< the mapper sends point normals (normalMC)
    bool GeometryShader = false; ///< edges are shown: a geometry shader is inserted
    /// VTK's lighting code: 0 unlit, 1 headlight (lightColor0 only), 2
    /// directional lights (lightDirectionVC<i>), 3 positional and spot lights
    /// too (lightPositionVC<i>, lightAttenuation<i>, ...).
    int LightComplexity = 0;
    int NumberOfLights = 0; ///< lights VTK declares uniforms for (lightColor0 ...)
    /// The fragment's scalar colour as VTK's colour code reads it (point
    /// scalars, a colour texture or cell scalars), or empty: plain material.
    std::string ScalarColor;
    /// vtkfxN is VTK's normal, which VTK 9.1 negates on back faces
    /// (gl_FrontFacing false); otherwise vtkfxN is the interpolated normal
    /// as the mesh gives it, or the face normal where there are none.
    bool NormalFlippedOnBackFaces = false;
    bool Edges = false; ///< VTK mixes edge colours into `diffuseColor` and `ambientColor`
    /// The stack's geometry shader emits a copy of every triangle (an effect
    /// asked for it, vtkFXEffect::GetDrawsTriangleCopy): in the fragment
    /// shader `vtkfxCopyVSOutput` (flat int) is 1 on the copy, 0 on the mesh.
    bool TriangleCopy = false;
    /// The vertex's opacity as the vertex shader can have it (GLSL float):
    /// the material's, times the alpha of the point's scalar colour or of
    /// the glyph instance's colour where VTK's fragment shader multiplies it
    /// in. Per-cell and texture alpha are not known per vertex.
    std::string VertexOpacity = "opacityUniform";
    /// The fragment's view-space position (vec3) as the fragment shader
    /// reads it, valid when the effect sets RequireView.
    std::string PositionVC;
    /// The mapper sends point tangents (a float Tangents array of three
    /// components: VTK 9.1 puts it in the VBO as tangentMC).
    bool PointTangents = false;
    /// An effect on the actor measures path lengths along the view rays
    /// (vtkFXEffect::MeasuresPaths: a translucent body). The fragment shader
    /// then has `uniform int vtkfxMeasuring` (non-zero while a pass measures
    /// the actor), and from the early code on `bool vtkfxPathKept` (true),
    /// `float vtkfxPathCut` (0) and `bool vtkfxPathEntry` (false): an effect
    /// that removes fragments, while measuring, sets vtkfxPathKept false
    /// instead of discarding (the fragment still bounds the path), and adds
    /// to vtkfxPathCut the fraction of the view ray from the eye to the
    /// fragment that it removes; one that draws a back face as the surface
    /// where the ray enters the kept part (a cutaway's cap) sets
    /// vtkfxPathEntry, before the measuring effect's code.
    bool PathMeasurement = false;
    /// The GLSL functions `float f(int i, vec3 positionVC)` (or `vec3 f`)
    /// giving the part of light i that reaches a point (1 lit, 0 in an umbra;
    /// a colour through a cookie), one for each effect on the actor that
    /// shapes the lights (vtkFXEffect::GetLightFactorFunction), in the
    /// stack's order; vtkFXLightModel multiplies each light's colour by all of
    /// them. Empty: none.
    std::vector<std::string> LightFactors;
    /// The variant of its code the effect chose before this draw (vtkFXEffect::
    /// ChooseVariant; 0, the exact code, for effects that never choose), and
    /// whether it is not 0 (a value computed per vertex and interpolated).
    int Variant = 0;
    bool PerVertex = false;
  };

  /// How finely the actor is tessellated on screen now, measured by the stack
  /// before each draw for the effects that weigh it (vtkFXEffect::
  /// UsesDrawScale): what interpolating a value per vertex costs in accuracy.
  struct DrawScale
  {
    /// The actor's triangles over the pixels its bounds cover; 0 where not
    /// known (bounds behind the eye, no renderer).
    double TrianglesPerPixel = 0.0;
    /// The largest angle, in radians, between two point normals of one
    /// triangle after the actor's transform; pi where not known (no point
    /// normals, a zero normal, a transform that is not a similarity).
    double NormalTurn = 3.14159265358979323846;
    /// The largest angle, in radians, one triangle subtends at the eye: 0
    /// under parallel projection; pi where not known (the eye in the bounds).
    double ViewTurn = 3.14159265358979323846;
  };

  ///@{
  /// Code by insertion point. Vertex: declarations, and code at the end of
  /// main (positions done). Fragment: declarations; code before VTK's
  /// lighting (change `opacity`, `diffuseColor`, `ambientColor`; they flow
  /// into the lit result); code after it (change `gl_FragData[0]`).
  std::string VertexDeclarations;
  std::string VertexImpl;
  std::string FragmentDeclarations;
  /// Fragment code at the start of main, after the derivatives and before
  /// VTK's depth, depth-peeling and clipping code: a discard here reaches
  /// every stage (vtkDualDepthPeelingPass's depth initialisation returns
  /// before VTK's clipping code). Only the values declared so far, and
  /// Context::PositionVC, are there.
  std::string FragmentEarly;
  std::string FragmentPreLight;
  std::string FragmentPostLight;
  /// Fragment code once VTK's colour is complete: after it multiplies in the
  /// actor's texture (which VTK does after lighting), before its depth-peeling
  /// and picking output. For an effect that decides the final colour whatever
  /// VTK made of it (a debugging view); lighting effects belong in
  /// FragmentPostLight, so that a texture modulates them as it does VTK's.
  std::string FragmentFinal;
  /// With Context::TriangleCopy: geometry-shader declarations (uniforms),
  /// and code run for each vertex of the copy (j = 3, 4, 5; the input vertex
  /// is `i`), after the original's values are set: it sets gl_Position, e.g.
  /// from `<name>VSOutput[i]`, and may `break` at j == 3 to emit no copy of
  /// this triangle.
  std::string GeometryDeclarations;
  std::string GeometryCopyImpl;
  ///@}

  ///@{
  /// Shared values the stack computes once (see the class description).
  bool RequireNormal = false;
  bool RequireView = false;
  bool RequireSide = false;
  bool RequireSeenNormal = false;
  bool RequireViewport = false;
  /// The vertex shader needs them too (not only as interpolated varyings).
  bool RequireVertexValues = false;
  /// With RequireVertexValues: this effect reads N and V in the vertex
  /// shader alone, so they are interpolated for it to no fragment.
  bool VertexValuesOnly = false;
  bool RequireModelFromView = false;
  /// `vec3 vtkfxT` in the fragment shader: the interpolated point tangent in
  /// view space (VTK's normal matrix, as VTK transforms tangents), not
  /// normalized; zero without Context::PointTangents.
  bool RequireTangent = false;
  ///@}

  /// A value computed in the vertex shader and interpolated: write
  /// `<name>VSOutput` in VertexImpl, read `<name>VSOutput` in the fragment
  /// code. The stack declares it in every stage (geometry shader included),
  /// once per name: effects that add the same name share it.
  void AddVarying(const std::string& type, const std::string& name);

  /// A GLSL function (or constant) emitted once per shader however many
  /// effects add it; `name` identifies it.
  void AddFunction(const std::string& name, const std::string& code);

  struct Varying
  {
    std::string Type, Name;
  };
  std::vector<Varying> Varyings;
  std::map<std::string, std::string> Functions;

  /// Appends another effect's code after this one's.
  void Append(const vtkFXShaderCode& other);

  ///@{
  /**
   * GLSL templates (glsl/vtkFX<Effect>Template.glsl): the fixed code of an
   * effect written as GLSL, in sections that each start with a line
   * `//VTKFX::Section NAME`, holding tags `@NAME@` that the effect fills
   * with what depends on the scene (its prefix, a line per light or per
   * cutter). Section returns section `name` of `glsl` (empty where there is
   * none: a programming error, reported as a warning). Fill returns `glsl` with
   * each `@NAME@` of `values` replaced; a tag left unfilled is a
   * programming error, reported as a warning and removed.
   */
  static std::string Section(const char* glsl, const std::string& name);
  static std::string Fill(
    const std::string& glsl, const std::vector<std::pair<std::string, std::string>>& values);
  ///@}
};

#endif
