// vtkfx toon shading (GLSL Programming/Unity, chapter 36): the book's
// stylized diffuse, outline and highlight tests with VTK's lights, written so
// that every input gives a finite value. Uses vtkfxSpecularFactor
// (vtkFXCommonFunctions.glsl).

// The unit direction L from the surface to one of VTK's lights and the
// light's attenuation at the surface (returned). `direction` is the way the
// light travels (view coordinates, unit), P the fragment's position, N its
// unit normal. Directional lights are not attenuated; positional ones by
// 1 / (a0 + a1 d + a2 d^2) and, with a cone angle below 90 degrees, limited to
// the cone with the spot exponent (VTK's model; the book's 1/d is a0 = 0,
// a1 = 1, a2 = 0).
float vtkfxToonLight(vec3 N, vec3 P, vec3 direction, vec3 position, vec3 attenuation,
  float coneAngle, float spotExponent, bool positional, out vec3 L)
{
  L = -direction;
  if (!positional)
  {
    return 1.0;
  }
  vec3 fromLight = P - position;
  float d = length(fromLight);
  // a fragment at the light itself is lit head-on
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

// The band of the diffuse term d = attenuation * max(0, N.L) among `bands`
// bands: band 0 below the threshold (the unlit colour), bands 1 ... bands-1
// splitting [threshold, 1] evenly. Two bands are the book's two colours.
int vtkfxToonBand(float d, float threshold, int bands)
{
  if (!(d >= threshold) || bands < 2)
  {
    return 0;
  }
  if (threshold >= 1.0)
  {
    return bands - 1;
  }
  float t = (min(d, 1.0) - threshold) / (1.0 - threshold);
  return min(bands - 1, 1 + int(floor(t * float(bands - 1))));
}

// The book's highlight test: the light is on the surface's side and the
// attenuated Phong term (R.V)^shininess exceeds half its maximum. Shininess 0
// counts as a factor of 1 (0^0 = 1), never pow(0, 0).
bool vtkfxToonHighlight(vec3 N, vec3 V, vec3 L, float attenuation, float shininess)
{
  if (!(dot(N, L) > 0.0))
  {
    return false;
  }
  float rv = max(0.0, dot(reflect(-L, N), V));
  return attenuation * vtkfxSpecularFactor(rv, shininess) > 0.5;
}
