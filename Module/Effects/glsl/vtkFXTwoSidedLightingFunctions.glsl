// vtkfx two-sided lighting (GLSL Programming/Unity, chapters 12 and 14): VTK's
// light model, written so that every input gives a finite value. Uses
// vtkfxSpecularFactor (vtkFXCommonFunctions.glsl).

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

// One of VTK's scene lights (complexities 2 and 3), Phong's model as VTK
// writes it: `direction` is the way the light travels (view coordinates,
// unit), P the fragment's or vertex's position, V the unit direction to the
// viewer. Positional lights are attenuated by 1 / (a0 + a1 d + a2 d^2) and,
// with a cone angle below 90 degrees, limited to the cone (spot exponent).
void vtkfxAddSceneLight(vec3 N, vec3 V, vec3 P, vec3 color, vec3 direction, vec3 position,
  vec3 attenuation, float coneAngle, float spotExponent, bool positional, float shininess,
  inout vec3 diffuse, inout vec3 specular)
{
  vec3 L = direction;
  float a = 1.0;
  if (positional)
  {
    vec3 toFragment = P - position;
    float d = length(toFragment);
    // a fragment at the light itself is lit head-on
    L = (d > 0.0 && !isinf(d)) ? toFragment / d : -N;
    float q = attenuation.x + attenuation.y * d + attenuation.z * d * d;
    a = (q > 0.0 && !isinf(q)) ? 1.0 / q : ((q > 0.0) ? 0.0 : 1.0);
    if (coneAngle < 90.0)
    {
      float c = dot(L, direction);
      a = (c >= cos(radians(coneAngle))) ? a * vtkfxSpecularFactor(c, spotExponent) : 0.0;
    }
  }
  float nl = a * dot(N, -L);
  if (nl > 0.0)
  {
    diffuse += nl * color;
    specular += a * vtkfxSpecularFactor(dot(reflect(L, N), V), shininess) * color;
  }
}
