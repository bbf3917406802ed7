// vtkfx normal map (book chapter 21): decoding a texel, the local frame, and the turned normal.

// The local normal n = normalize(s m_x, s m_y, m_z) from a texel: m = 2 rgb - 1 (rgb), or
// m_xy = 2 (a, g) - 1 and m_z = sqrt(1 - m_x^2 - m_y^2) (ag, the book's Unity maps). A texel
// that decodes to no direction (all 0.5 grey with s = 0 and m_z = 0) gives the smooth normal.
vec3 vtkfxNormalMapDecode(vec4 texel, bool ag, float s)
{
  vec3 m;
  if (ag)
  {
    m.xy = 2.0 * texel.ag - vec2(1.0);
    m.z = sqrt(max(0.0, 1.0 - dot(m.xy, m.xy)));
  }
  else
  {
    m = 2.0 * texel.rgb - vec3(1.0);
  }
  vec3 n = vec3(s * m.xy, m.z);
  return vtkfxSafeNormalize(n) ? n : vec3(0.0, 0.0, 1.0);
}

// Schueler's cotangent frame ("Normal Mapping without Precomputed Tangents", ShaderX5, 2006):
// the directions in which u and v grow on the pixel's triangle, from the screen-space
// derivatives of the position (dp1, dp2) and of the coordinates (duv1, duv2), with N the
// smooth normal. Exact on a flat triangle for any affine mapping, mirrored ones included.
void vtkfxNormalMapCotangents(
  vec3 N, vec3 dp1, vec3 dp2, vec2 duv1, vec2 duv2, out vec3 T, out vec3 B)
{
  vec3 dp2perp = cross(dp2, N);
  vec3 dp1perp = cross(N, dp1);
  T = dp2perp * duv1.x + dp1perp * duv2.x;
  B = dp2perp * duv1.y + dp1perp * duv2.y;
}

// n_x T + n_y B + n_z N, normalized, with T and B made orthogonal to the unit normal N and
// normalized; N where T or B has no part off N (a degenerate mapping, zero tangents).
vec3 vtkfxNormalMapTurn(vec3 N, vec3 T, vec3 B, vec3 n)
{
  T -= N * dot(N, T);
  B -= N * dot(N, B);
  if (!vtkfxSafeNormalize(T) || !vtkfxSafeNormalize(B))
  {
    return N;
  }
  vec3 turned = n.x * T + n.y * B + n.z * N;
  return vtkfxSafeNormalize(turned) ? turned : N;
}
