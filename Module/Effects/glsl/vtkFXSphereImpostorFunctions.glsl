// vtkFXSphereImpostorMapper: the view ray against the sphere.

// The ray o + t dir (unit dir) against the sphere (c, r): the nearer
// crossing the camera sees (in front of the eye, between the near and far
// planes), else the farther one (the inside of a sphere the near plane cuts
// or the eye is in), as a view-space point, the normal facing the viewer
// (outward at the near crossing, inward at the far one) and the window
// depth. False: no crossing seen. The crossings come from the ray's nearest
// point to the centre, not from b^2 - ac, which loses them in float for a
// sphere far from the eye.
bool vtkfxSphereImpostorHit(vec3 o, vec3 dir, vec3 c, float r, mat4 project, out vec3 p,
  out vec3 n, out float depth)
{
  vec3 oc = o - c;
  float nearest = -dot(oc, dir);
  vec3 off = oc + nearest * dir;
  float h = r * r - dot(off, off);
  p = vec3(0.0);
  n = vec3(0.0, 0.0, 1.0);
  depth = 1.0;
  if (!(h >= 0.0))
  {
    return false;
  }
  float s = sqrt(h);
  for (int k = 0; k < 2; ++k)
  {
    vec3 q = o + (k == 0 ? nearest - s : nearest + s) * dir;
    vec4 clip = project * vec4(q, 1.0);
    float z = clip.z / clip.w;
    if (clip.w > 0.0 && z >= -1.0 && z <= 1.0)
    {
      p = q;
      n = (k == 0 ? 1.0 : -1.0) * (q - c) / r;
      depth = 0.5 * (gl_DepthRange.diff * z + gl_DepthRange.near + gl_DepthRange.far);
      return true;
    }
  }
  return false;
}
