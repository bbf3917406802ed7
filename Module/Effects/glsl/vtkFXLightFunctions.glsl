// vtkfx's one light model: VTK 9.1's lights (headlight, directional,
// positional with attenuation, spot) as its generated shaders use them, for
// every effect that lights anything; vtkFXLightModel emits the calls. Written
// so that every input gives a finite value. Uses vtkfxSpecularFactor
// (vtkFXCommonFunctions.glsl).

// The unit direction L from the surface to one of VTK's lights, and the
// light's attenuation at the surface (returned). `direction` is the way the
// light travels (view coordinates, unit), P the surface point's position, N
// its unit normal. Directional lights are not attenuated; positional ones by
// 1 / (a0 + a1 d + a2 d^2) and, with a cone angle below 90 degrees, limited to
// the cone with the spot exponent (the book's 1/d is a0 = 0, a1 = 1, a2 = 0).
float vtkfxLightVector(vec3 N, vec3 P, vec3 direction, vec3 position, vec3 attenuation,
  float coneAngle, float spotExponent, bool positional, out vec3 L)
{
  L = -direction;
  if (!positional)
  {
    return 1.0;
  }
  vec3 fromLight = P - position;
  float d = length(fromLight);
  // a point at the light itself is lit head-on
  vec3 toFragment = (d > 0.0 && !isinf(d)) ? fromLight / d : -N;
  L = -toFragment;
  float q = attenuation.x + attenuation.y * d + attenuation.z * d * d;
  float a = (q > 0.0 && !isinf(q)) ? 1.0 / q : ((q > 0.0) ? 0.0 : 1.0);
  if (coneAngle < 90.0)
  {
    float c = dot(toFragment, direction);
    a = (c >= cos(radians(coneAngle))) ? a * vtkfxSpecularFactor(c, spotExponent) : 0.0;
  }
  return a;
}

// VTK's headlight (light complexity 1): the light and the highlight's half
// vector along the view axis, so N.L = N.H = N.z. Adds the light's diffuse
// and specular factors for unit normal N.
void vtkfxAddHeadlight(vec3 N, vec3 color, float shininess, inout vec3 diffuse, inout vec3 specular)
{
  float nl = max(0.0, N.z);
  diffuse += nl * color;
  // no highlight from a light behind the surface (the book's rule)
  specular += ((nl > 0.0) ? vtkfxSpecularFactor(nl, shininess) : 0.0) * color;
}

// Phong's model as VTK writes it, for a scene light whose unit direction L
// and attenuation a come from vtkfxLightVector; V is the unit direction to
// the viewer. Adds the light's diffuse and specular factors for unit normal N.
void vtkfxAddLight(vec3 N, vec3 V, vec3 L, float a, vec3 color, float shininess,
  inout vec3 diffuse, inout vec3 specular)
{
  float nl = a * dot(N, L);
  if (nl > 0.0)
  {
    diffuse += nl * color;
    specular += a * vtkfxSpecularFactor(dot(reflect(-L, N), V), shininess) * color;
  }
}
