//VTK::System::Dec
// vtkfx planar shadows, stage 3 of 3 (vtkFXPlanarShadowPass): the shadow's
// colour over the image where the casters' projection marked the mask and
// the visible surface lies on the plane. Positions are rebuilt in view
// coordinates (relative to the camera: precise at any world offset).
in vec2 texCoord;
uniform sampler2D depthTexture;
uniform sampler2D maskTexture;
uniform mat4 inverseProjection; // NDC to view coordinates
uniform ivec2 size;
uniform vec4 planeVC;   // unit normal and offset in view coordinates
uniform float tolerance; // relative to the distance from the camera
uniform vec4 color;     // the shadow's colour and opacity
//VTK::Output::Dec

void main()
{
  ivec2 p = clamp(ivec2(texCoord * vec2(size)), ivec2(0), size - 1);
  float d = texelFetch(depthTexture, p, 0).r;
  if (texelFetch(maskTexture, p, 0).r < 0.5 || d >= 1.0)
  {
    discard; // no caster projects here, or nothing is drawn
  }
  vec4 ndc = vec4((vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0, d * 2.0 - 1.0, 1.0);
  vec4 v = inverseProjection * ndc;
  vec3 P = v.xyz / v.w;
  float h = dot(planeVC.xyz, P) + planeVC.w;
  // the surface seen here is the plane's, not a caster standing over it
  if (!(abs(h) <= tolerance * length(P)))
  {
    discard;
  }
  gl_FragData[0] = color;
}
