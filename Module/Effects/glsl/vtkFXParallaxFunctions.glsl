// vtkfx parallax (book chapter 22): the texture coordinates where the view ray meets a height
// field above and below the surface drawn.

// The in-plane gradients gu and gv of the texture coordinates on the pixel's triangle, from
// the screen-space derivatives of the position (dp1, dp2) and of the coordinates (duv1, duv2):
// gu.dp_k = duv_k.x, gv.dp_k = duv_k.y. Solved on dp scaled to unit length (the same at any
// scene size); false where the triangle is degenerate on screen (seen edge-on).
bool vtkfxParallaxGradients(vec3 dp1, vec3 dp2, vec2 duv1, vec2 duv2, out vec3 gu, out vec3 gv)
{
  gu = vec3(0.0);
  gv = vec3(0.0);
  float m = max(dot(dp1, dp1), dot(dp2, dp2));
  if (!(m > 0.0) || isinf(m) || isnan(m))
  {
    return false;
  }
  float s = inversesqrt(m);
  vec3 e1 = s * dp1, e2 = s * dp2;
  float a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2);
  float det = a * c - b * b;
  if (!(det > 1e-12))
  {
    return false;
  }
  vec2 ku = vec2(c * duv1.x - b * duv2.x, a * duv2.x - b * duv1.x) / det;
  vec2 kv = vec2(c * duv1.y - b * duv2.y, a * duv2.y - b * duv1.y) / det;
  gu = s * (ku.x * e1 + ku.y * e2);
  gv = s * (kv.x * e1 + kv.y * e2);
  return true;
}

// The height field above the surface at uv: scale (h - 1/2), h the map's first channel.
float vtkfxParallaxHeight(sampler2D heights, vec2 uv, float scale)
{
  return scale * (textureLod(heights, uv, 0.0).r - 0.5); // in loops: no derivatives
}

// uv moved to where the view ray meets the height field, for the surface point of unit normal
// n (towards the unit direction to the viewer V) whose coordinates grow by gu and gv. method 0:
// the book's one step (Kaneko et al. 2001), the offset clamped to +-maxOffset; 1: steep
// parallax, the first of `steps` layers from the top down that the ray reaches below the field
// (McGuire and McGuire 2005); 2: relief mapping, steep's layers then `refine` bisections
// between the last layer above and the first below (Policarpo, Oliveira and Comba 2005).
vec2 vtkfxParallax(sampler2D heights, vec2 uv, vec3 V, vec3 n, vec3 gu, vec3 gv, float scale,
  int method, int steps, int refine, float maxOffset)
{
  float vn = max(dot(V, n), 1e-3); // grazing: the offsets stay finite
  vec3 vt = V - n * dot(V, n);
  vec2 w = vec2(dot(gu, vt), dot(gv, vt)) / vn; // the coordinates per unit of height on the ray
  if (method == 0)
  {
    float h = vtkfxParallaxHeight(heights, uv, scale);
    return uv + clamp(h * w, vec2(-maxOffset), vec2(maxOffset));
  }
  float dz = scale / float(max(steps, 1));
  float z = 0.5 * scale, above = z;
  for (int i = 0; i <= steps; ++i)
  {
    z = 0.5 * scale - float(i) * dz;
    if (z <= vtkfxParallaxHeight(heights, uv + z * w, scale))
    {
      break; // the first layer below the field (the bottom layer always is)
    }
    above = z;
  }
  if (method == 2 && z < above)
  {
    float below = z;
    for (int k = 0; k < refine; ++k)
    {
      float mid = 0.5 * (above + below);
      if (mid <= vtkfxParallaxHeight(heights, uv + mid * w, scale))
      {
        below = mid;
      }
      else
      {
        above = mid;
      }
    }
    z = 0.5 * (above + below);
  }
  return uv + z * w;
}
