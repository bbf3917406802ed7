//VTK::System::Dec
// vtkfx screen-space outlines, step 2 of 4 (vtkFXOutlinePass): the edge
// pixels, from the normal buffer of step 1. A pixel is an edge pixel when
// - it is in front of a depth discontinuity along x or y: the second
//   difference of its nearness m exceeds depthThreshold times |m| (zero on
//   any plane); only the nearer side is marked, so the line starts on the
//   object; on the image's border, where the far neighbour is unknown, never;
// - or its normal and its right or upper neighbour's differ by more than
//   the crease angle, on one surface (no depth jump between them).
// Background pixels are never edge pixels.
in vec2 texCoord;
uniform sampler2D surface; // xyz: unit normal (0: background), w: nearness
uniform ivec2 size;
uniform float depthThreshold;
uniform float creaseCosine; // below -1: no creases
//VTK::Output::Dec

vec4 surfaceAt(ivec2 p)
{
  return texelFetch(surface, clamp(p, ivec2(0), size - 1), 0);
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(size)); // the texel this fragment covers
  vec4 s = surfaceAt(p);
  if (dot(s.xyz, s.xyz) == 0.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float scale = depthThreshold * abs(s.w);
  bool edge = false;
  for (int axis = 0; axis < 2 && !edge; ++axis)
  {
    ivec2 step = axis == 0 ? ivec2(1, 0) : ivec2(0, 1);
    bool inside = all(greaterThanEqual(p - step, ivec2(0))) && all(lessThan(p + step, size));
    edge = inside && 2.0 * s.w - surfaceAt(p - step).w - surfaceAt(p + step).w > scale;
  }
  for (int axis = 0; axis < 2 && !edge && creaseCosine >= -1.0; ++axis)
  {
    ivec2 q = p + (axis == 0 ? ivec2(1, 0) : ivec2(0, 1));
    vec4 t = surfaceAt(q);
    bool sameSurface = all(lessThan(q, size)) && dot(t.xyz, t.xyz) > 0.0 &&
      abs(t.w - s.w) <= 4.0 * scale;
    edge = sameSurface && dot(s.xyz, t.xyz) < creaseCosine;
  }
  gl_FragData[0] = vec4(edge ? 1.0 : 0.0);
}
