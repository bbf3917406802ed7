// vtkfx brushed metal (chapter 30 of the Wikibook "GLSL Programming/Unity"):
// Ward's anisotropic highlights (Ward, "Measuring and Modeling Anisotropic
// Reflection", SIGGRAPH 1992, equation 5b, in the book's form). Uses
// vtkfxSafeNormalize (vtkFXCommonFunctions.glsl).

// The unit brush direction on the surface of unit normal N from a direction
// t (a point tangent or an axis): t's part in the tangent plane. False where
// that part is below a thousandth of t (t along N: its direction would be
// rounding noise), zero, NaN or infinite (no tangent).
bool vtkfxBrushDirection(vec3 N, vec3 t, out vec3 T)
{
  T = t - N * dot(N, t);
  return dot(T, T) > 1e-6 * dot(t, t) && vtkfxSafeNormalize(T);
}

// Adds one light's diffuse term max(0, N.L) and Ward's highlight
//   sqrt(N.L / N.V) exp(-2 ((H.T / ax)^2 + (H.B / ay)^2) / (1 + H.N))
// for N.L > 0 and N.V > 0, with L the unit direction to the light, a its
// attenuation, C its colour, H the half vector and B = N x T. Without a brush
// direction the highlight is isotropic with ax ay as the squared roughness:
// (H.T)^2 + (H.B)^2 = 1 - (H.N)^2 for any T in the tangent plane.
void vtkfxAddWard(vec3 N, vec3 V, vec3 L, float a, vec3 C, vec3 T, bool brushed, float ax,
  float ay, inout vec3 diffuse, inout vec3 specular)
{
  float nl = dot(N, L);
  if (!(nl > 0.0))
  {
    return;
  }
  diffuse += a * nl * C;
  float nv = dot(N, V);
  vec3 H = L + V;
  if (!(nv > 0.0) || !vtkfxSafeNormalize(H))
  {
    return;
  }
  float hn = dot(H, N);
  float e;
  if (brushed)
  {
    float ht = dot(H, T) / ax;
    float hb = dot(H, cross(N, T)) / ay;
    e = ht * ht + hb * hb;
  }
  else
  {
    e = max(0.0, 1.0 - hn * hn) / (ax * ay);
  }
  specular += a * sqrt(nl / nv) * exp(-2.0 * e / (1.0 + hn)) * C;
}
