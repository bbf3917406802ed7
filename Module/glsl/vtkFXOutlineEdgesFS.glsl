//VTK::System::Dec
// vtkfx screen-space outlines, step 1 of 3 (vtkFXOutlinePass): the edge
// pixels, from the depth buffer alone. A pixel is an edge pixel when
// - it is in front of a depth discontinuity along x or y: the second
//   difference of its "nearness" m (1 / distance in perspective, view z in
//   parallel projection; both are affine in screen space on any plane, so a
//   slanted plane gives none) exceeds depthThreshold times |m|; only the
//   nearer side is marked, so the line starts on the object;
// - or the surface normals of it and its right or upper neighbour (rebuilt
//   from the depths: the geometric normals, the normal buffer of this pass)
//   differ by more than the crease angle, on one surface (no depth jump).
// Background pixels (depth 1) are never edge pixels.
in vec2 texCoord;
uniform sampler2D depthTexture;
uniform mat4 inverseProjection; // NDC to view coordinates
uniform ivec2 size;
uniform int parallel;
uniform float depthThreshold;
uniform float creaseCosine; // below -1: no creases
//VTK::Output::Dec

float depthAt(ivec2 p)
{
  return texelFetch(depthTexture, clamp(p, ivec2(0), size - 1), 0).r;
}

vec3 positionAt(ivec2 p)
{
  float d = depthAt(p);
  vec4 ndc = vec4((vec2(clamp(p, ivec2(0), size - 1)) + 0.5) / vec2(size) * 2.0 - 1.0,
    d * 2.0 - 1.0, 1.0);
  vec4 v = inverseProjection * ndc;
  return v.xyz / v.w;
}

float nearness(ivec2 p)
{
  if (parallel != 0)
  {
    return positionAt(p).z;
  }
  if (depthAt(p) >= 1.0)
  {
    return 0.0; // infinitely far
  }
  return 1.0 / max(-positionAt(p).z, 1e-30);
}

// The geometric normal at p, from the one-sided differences that stay on
// p's surface (the smaller depth change on each axis, the inner side on the
// image's border).
vec3 normalAt(ivec2 p)
{
  vec3 P = positionAt(p);
  vec3 L = positionAt(p - ivec2(1, 0)), R = positionAt(p + ivec2(1, 0));
  vec3 D = positionAt(p - ivec2(0, 1)), U = positionAt(p + ivec2(0, 1));
  bool right = p.x == 0 || (p.x < size.x - 1 && abs(R.z - P.z) < abs(P.z - L.z));
  bool up = p.y == 0 || (p.y < size.y - 1 && abs(U.z - P.z) < abs(P.z - D.z));
  vec3 dx = right ? R - P : P - L;
  vec3 dy = up ? U - P : P - D;
  vec3 n = cross(dx, dy);
  float l = length(n);
  return (l > 0.0 && !isinf(l)) ? n / l : vec3(0.0, 0.0, 1.0);
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(size)); // the texel this fragment covers
  if (depthAt(p) >= 1.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float m = nearness(p);
  float scale = depthThreshold * abs(m);
  bool edge = false;
  for (int axis = 0; axis < 2 && !edge; ++axis)
  {
    ivec2 step = axis == 0 ? ivec2(1, 0) : ivec2(0, 1);
    // on the image's border the far neighbour is unknown: no depth edge there
    bool inside = all(greaterThanEqual(p - step, ivec2(0))) && all(lessThan(p + step, size));
    edge = inside && 2.0 * m - nearness(p - step) - nearness(p + step) > scale;
  }
  if (!edge && creaseCosine >= -1.0)
  {
    vec3 n = normalAt(p);
    for (int axis = 0; axis < 2 && !edge; ++axis)
    {
      ivec2 q = p + (axis == 0 ? ivec2(1, 0) : ivec2(0, 1));
      bool sameSurface = all(lessThan(q, size)) && depthAt(q) < 1.0 &&
        abs(nearness(q) - m) <= 4.0 * scale;
      edge = sameSurface && dot(n, normalAt(q)) < creaseCosine;
    }
  }
  gl_FragData[0] = vec4(edge ? 1.0 : 0.0);
}
