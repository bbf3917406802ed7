// vtkfx cutaways (GLSL Programming/Unity, chapter 6): each cutter's signed
// distance in its own frame, positive inside the region it cuts away, and
// the stretch of a ray inside that region, for the caps.

// Distance margins: a point within 1e-6 of the cutter's size (and of its
// distance from the frame's origin) of the boundary counts as kept, so that a
// face lying on the cutter stays, whatever the scale.
float vtkfxCutTolerance(vec3 q, float size)
{
  return 1e-6 * (length(q) + size);
}

// Signed distances, positive inside the region a cutter cuts away, and the
// cutter's size for the margin. The plane N.q = D cuts away N.q > D (the side
// N points to).
float vtkfxCutPlane(vec3 q, vec4 plane)
{
  float l = max(length(plane.xyz), 1e-30);
  return (dot(plane.xyz, q) - plane.w) / l;
}
float vtkfxCutPlaneSize(vec4 plane)
{
  return abs(plane.w) / max(length(plane.xyz), 1e-30);
}

// A sphere (centre, radius) cuts away its inside.
float vtkfxCutSphere(vec3 q, vec4 sphere)
{
  return sphere.w - length(q - sphere.xyz);
}

// A box [lo, hi] cuts away its inside.
float vtkfxCutBox(vec3 q, vec3 lo, vec3 hi)
{
  vec3 a = min(q - lo, hi - q);
  return min(a.x, min(a.y, a.z));
}

// The parameters t of the ray q0 + t dq inside each region, as (t in,
// t out); empty when in > out; +-1e30 for no end.
vec2 vtkfxPlaneInterval(vec3 q0, vec3 dq, vec4 plane)
{
  float f0 = dot(plane.xyz, q0) - plane.w;
  float df = dot(plane.xyz, dq);
  if (abs(df) < 1e-30)
  {
    return f0 > 0.0 ? vec2(-1e30, 1e30) : vec2(1.0, 0.0);
  }
  float t = -f0 / df;
  return df > 0.0 ? vec2(t, 1e30) : vec2(-1e30, t);
}

// From the ray's nearest point to the centre, not b^2 - ac: that difference
// of two large numbers (a sphere far from the eye) loses the chord near the
// sphere's outline in float.
vec2 vtkfxSphereInterval(vec3 q0, vec3 dq, vec4 sphere)
{
  vec3 o = q0 - sphere.xyz;
  float a = dot(dq, dq);
  if (!(a > 0.0))
  {
    return vec2(1.0, 0.0);
  }
  float nearest = -dot(o, dq) / a;
  vec3 off = o + nearest * dq; // from the centre to the ray's nearest point
  float h = sphere.w * sphere.w - dot(off, off);
  if (h < 0.0)
  {
    return vec2(1.0, 0.0);
  }
  float r = sqrt(h / a);
  return vec2(nearest - r, nearest + r);
}

vec2 vtkfxBoxInterval(vec3 q0, vec3 dq, vec3 lo, vec3 hi)
{
  float tin = -1e30, tout = 1e30;
  for (int k = 0; k < 3; ++k)
  {
    if (abs(dq[k]) < 1e-30)
    {
      if (q0[k] < lo[k] || q0[k] > hi[k])
      {
        return vec2(1.0, 0.0);
      }
      continue;
    }
    float t1 = (lo[k] - q0[k]) / dq[k], t2 = (hi[k] - q0[k]) / dq[k];
    tin = max(tin, min(t1, t2));
    tout = min(tout, max(t1, t2));
  }
  return vec2(tin, tout);
}

// The box face a point on its boundary lies on, as an outward normal.
vec3 vtkfxBoxNormal(vec3 q, vec3 lo, vec3 hi)
{
  vec3 dlo = abs(q - lo), dhi = abs(hi - q);
  vec3 n = vec3(0.0);
  float best = 1e30;
  for (int k = 0; k < 3; ++k)
  {
    if (dlo[k] < best)
    {
      best = dlo[k];
      n = vec3(0.0);
      n[k] = -1.0;
    }
    if (dhi[k] < best)
    {
      best = dhi[k];
      n = vec3(0.0);
      n[k] = 1.0;
    }
  }
  return n;
}
