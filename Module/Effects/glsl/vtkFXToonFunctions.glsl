// vtkfx toon shading (GLSL Programming/Unity, chapter 36): the book's
// stylized diffuse, outline and highlight tests, written so that every input
// gives a finite value; the lights come from vtkFXLightFunctions.glsl. Uses
// vtkfxSpecularFactor (vtkFXCommonFunctions.glsl).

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
