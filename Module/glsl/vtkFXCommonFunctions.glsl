// vtkfx: helpers every effect's shader code may use (emitted once a shader).

// Normalizes v in place; false (v unchanged) when v is zero, infinite or NaN,
// where GLSL's normalize is undefined. Dividing by the largest component
// first keeps dot(v, v) finite for lengths up to the float range.
bool vtkfxSafeNormalize(inout vec3 v)
{
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m > 0.0) || isinf(m))
  {
    return false;
  }
  v = normalize(v / m);
  return true;
}
