// vtkfx shader debugging (chapter 4 of the Wikibook "GLSL Programming/Unity"):
// values drawn as colours. Needs vtkfxSafeNormalize (vtkFXCommonFunctions.glsl).

// A direction turned by `m` (view to world) as the colour (w + 1) / 2 of the
// unit vector w; black, which no unit vector maps to, where v is not a
// direction (`valid` false, or zero, infinite or NaN after the turn).
vec3 vtkfxDebugDirection(mat4 m, vec3 v, bool valid)
{
  vec3 w = mat3(m) * v;
  if (!valid || !vtkfxSafeNormalize(w))
  {
    return vec3(0.0);
  }
  return 0.5 * (w + vec3(1.0));
}

