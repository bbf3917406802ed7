//VTK::System::Dec
// vtkfx screen-space outlines, step 1 of 4 (vtkFXOutlinePass): the normal
// buffer, from the depth buffer alone. Per pixel: xyz the surface's unit
// geometric normal in view space (0 on the background), w its "nearness" m:
// 1 / distance in perspective, view z in parallel projection. Both kinds of
// m are affine in screen space on any plane, however slanted.
in vec2 texCoord;
uniform sampler2D depthTexture;
uniform mat4 inverseProjection; // NDC to view coordinates
uniform ivec2 size;
uniform int parallel;
//VTK::Output::Dec

float depthAt(ivec2 p)
{
  return texelFetch(depthTexture, clamp(p, ivec2(0), size - 1), 0).r;
}

vec3 positionAt(ivec2 p)
{
  p = clamp(p, ivec2(0), size - 1);
  vec4 ndc = vec4((vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0, depthAt(p) * 2.0 - 1.0, 1.0);
  vec4 v = inverseProjection * ndc;
  return v.xyz / v.w;
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(size)); // the texel this fragment covers
  float d = depthAt(p);
  vec3 P = positionAt(p);
  float m = (parallel != 0) ? P.z : ((d >= 1.0) ? 0.0 : 1.0 / max(-P.z, 1e-30));
  if (d >= 1.0)
  {
    gl_FragData[0] = vec4(0.0, 0.0, 0.0, m); // the background: no normal
    return;
  }
  // one-sided differences that stay on p's surface: the smaller depth change
  // on each axis, the inner side on the image's border
  vec3 L = positionAt(p - ivec2(1, 0)), R = positionAt(p + ivec2(1, 0));
  vec3 D = positionAt(p - ivec2(0, 1)), U = positionAt(p + ivec2(0, 1));
  bool right = p.x == 0 || (p.x < size.x - 1 && abs(R.z - P.z) < abs(P.z - L.z));
  bool up = p.y == 0 || (p.y < size.y - 1 && abs(U.z - P.z) < abs(P.z - D.z));
  vec3 n = cross(right ? R - P : P - L, up ? U - P : P - D);
  float l = length(n);
  gl_FragData[0] = vec4((l > 0.0 && !isinf(l)) ? n / l : vec3(0.0, 0.0, 1.0), m);
}
