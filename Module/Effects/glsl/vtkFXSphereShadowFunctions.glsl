// vtkfx soft shadows of spheres (vtkFXSphereShadowEffect; chapter 35 of the
// Wikibook "GLSL Programming/Unity"): the part of a spherical light that a
// point sees past many spheres. The spheres live in a uniform grid the effect
// builds on the CPU, in one buffer texture: texels [0, cells) hold each
// cell's (first texel, count), the rest the cells' spheres (centre in grid
// coordinates, radius). A point walks the cells along its ray to the light
// and multiplies 1 - w of each sphere it meets; a sphere is counted in the
// one cell that holds the ray's point nearest its centre (it is listed in
// every cell within its radius plus the penumbra margin of that point).
uniform samplerBuffer vtkfxShadowGrid;
uniform vec3 vtkfxShadowDims;        // cells per axis (whole numbers)
uniform vec3 vtkfxShadowCellSize;    // grid units per cell, each axis
uniform float vtkfxShadowMaxRadius;  // the largest sphere's radius
uniform mat4 vtkfxShadowFromVC;      // view coordinates to grid coordinates
uniform vec4 vtkfxShadowLights[8];   // per light: towards it (w 0) or its position (w 1)
uniform float vtkfxShadowLightRadius[8]; // radians (directional) or grid units (positional)

// The book's level of shadowing w of a point by one sphere at S (relative to
// the point) of radius r, for a light in unit direction L at distance
// lightDistance (1 for a directional light, whose radius rl is an angle):
// d approximates the signed distance of the light's centre from the tangent
// through the point, and w rises smoothly from 0 to 1 as d goes from rl to -rl.
float vtkfxSphereShadowLevel(vec3 S, float r, vec3 L, float lightDistance, float rl, bool positional)
{
  float sd = length(S);
  if (!(sd > 0.0))
  {
    return 0.0;
  }
  vec3 Sd = S / sd;
  float d = lightDistance * (asin(min(1.0, length(cross(L, Sd)))) - asin(min(1.0, r / sd)));
  float w = smoothstep(-1.0, 1.0, -d / max(rl, 1e-6));
  w *= smoothstep(0.0, 0.2, dot(L, Sd)); // no shadow from a sphere behind the point
  if (positional)
  {
    w *= smoothstep(0.0, r, lightDistance - sd); // nor from one behind the light
  }
  return w;
}

// The part of light i that the point at view-space position P sees, 1 - w
// multiplied over the spheres along its ray to the light.
float vtkfxSphereShadowVisibility(int i, vec3 positionVC)
{
  if (i >= 8)
  {
    return 1.0; // VTK's ninth light and beyond: unshadowed
  }
  ivec3 dims = ivec3(vtkfxShadowDims + 0.5);
  vec3 P = (vtkfxShadowFromVC * vec4(positionVC, 1.0)).xyz;
  vec4 light = vtkfxShadowLights[i];
  float rl = vtkfxShadowLightRadius[i];
  bool positional = light.w > 0.5;
  vec3 L = light.xyz;
  float lightDistance = 1.0, reach = 1e30;
  if (positional)
  {
    L = light.xyz - P;
    lightDistance = length(L);
    if (!(lightDistance > 0.0) || isinf(lightDistance))
    {
      return 1.0;
    }
    L /= lightDistance;
    reach = lightDistance + vtkfxShadowMaxRadius;
  }
  // the ray's stretch inside the grid's box
  vec3 size = vec3(dims) * vtkfxShadowCellSize;
  vec3 inv = vec3(L.x != 0.0 ? 1.0 / L.x : 1e30, L.y != 0.0 ? 1.0 / L.y : 1e30,
    L.z != 0.0 ? 1.0 / L.z : 1e30);
  vec3 ta = -P * inv, tb = (size - P) * inv;
  vec3 tn = min(ta, tb), tf = max(ta, tb);
  float tEnter = max(max(max(tn.x, tn.y), tn.z), 0.0);
  float tExit = min(min(min(tf.x, tf.y), tf.z), reach);
  if (!(tEnter < tExit))
  {
    return 1.0;
  }
  // a 3D DDA over the cells from where the ray enters
  vec3 start = P + tEnter * L;
  ivec3 cell = clamp(ivec3(floor(start / vtkfxShadowCellSize)), ivec3(0), dims - 1);
  ivec3 stepDir = ivec3(sign(L));
  vec3 boundary = (vec3(cell) + max(vec3(stepDir), vec3(0.0))) * vtkfxShadowCellSize;
  vec3 tNext = vec3(stepDir.x != 0 ? (boundary.x - P.x) * inv.x : 1e30,
    stepDir.y != 0 ? (boundary.y - P.y) * inv.y : 1e30,
    stepDir.z != 0 ? (boundary.z - P.z) * inv.z : 1e30);
  vec3 tDelta = vtkfxShadowCellSize * abs(inv);
  float visible = 1.0;
  float t0 = tEnter;
  int steps = dims.x + dims.y + dims.z;
  for (int k = 0; k < steps; ++k)
  {
    float t1 = min(min(min(tNext.x, tNext.y), tNext.z), tExit);
    int index = cell.x + dims.x * (cell.y + dims.y * cell.z);
    vec4 entry = texelFetch(vtkfxShadowGrid, index);
    int first = int(entry.x), count = int(entry.y);
    for (int j = 0; j < count; ++j)
    {
      vec4 sphere = texelFetch(vtkfxShadowGrid, first + j);
      vec3 S = sphere.xyz - P;
      float along = dot(S, L);
      // the first cell also takes what lies before the box (the grid's margin covers it)
      // w is 0 unless the ray passes within r + |S| rl / |L| of the centre
      // (sin(a + b) <= sin a + b): most spheres end here, before any asin
      float reach2 = sphere.w + length(S) * rl / lightDistance;
      if ((along >= t0 || k == 0) && along < t1 && along > 0.0 &&
        dot(S, S) - along * along < 1.0001 * reach2 * reach2)
      {
        visible *= 1.0 - vtkfxSphereShadowLevel(S, sphere.w, L, lightDistance, rl, positional);
      }
    }
    if (visible < 1e-4 || t1 >= tExit)
    {
      break;
    }
    // on to the neighbour across the nearest boundary
    if (tNext.x <= tNext.y && tNext.x <= tNext.z)
    {
      cell.x += stepDir.x;
      tNext.x += tDelta.x;
    }
    else if (tNext.y <= tNext.z)
    {
      cell.y += stepDir.y;
      tNext.y += tDelta.y;
    }
    else
    {
      cell.z += stepDir.z;
      tNext.z += tDelta.z;
    }
    if (any(lessThan(cell, ivec3(0))) || any(greaterThanEqual(cell, dims)))
    {
      break;
    }
    t0 = t1;
  }
  return visible;
}
