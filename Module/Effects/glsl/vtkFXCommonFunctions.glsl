// vtkfx: helpers every effect's shader code may use (emitted once a shader).

// Normalizes v in place; false (v unchanged) when v is zero, infinite or NaN,
// where GLSL's normalize is undefined. Lengths from about 1e-18 to 1e18 are
// normalized (dot(v, v) stays a normal float). NaN is tested by name: Mesa 26's
// compiler does not keep !(l2 > x) true for a NaN l2 (Mesa 22 and 25 did).
bool vtkfxSafeNormalize(inout vec3 v)
{
  float l2 = dot(v, v);
  if (!(l2 > 1e-36) || isinf(l2) || isnan(l2))
  {
    return false;
  }
  v *= inversesqrt(l2);
  return true;
}

// |cos| of the angle between a and b, |a.b| / (|a| |b|), clamped to [0, 1];
// -1 when either is zero, infinite or NaN. One inverse square root, for
// effects that need only the angle (cheaper than normalizing both).
float vtkfxAbsCosine(vec3 a, vec3 b)
{
  float l2 = dot(a, a) * dot(b, b);
  if (!(l2 > 1e-36) || isinf(l2) || isnan(l2))
  {
    return -1.0;
  }
  return min(abs(dot(a, b)) * inversesqrt(l2), 1.0);
}

// x^p for x in [0, 1] and p >= 0 with 0^0 = 1 (the limit of x^0; GLSL leaves
// pow(0, 0) undefined) and 0^p = 0 for p > 0 (pow's log2(0) is avoided).
float vtkfxSpecularFactor(float x, float p)
{
  if (!(p > 0.0))
  {
    return 1.0;
  }
  return (x > 0.0) ? pow(min(x, 1.0), p) : 0.0;
}
