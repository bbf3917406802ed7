//VTK::System::Dec
// vtkfx projector, stage 2 of 2 (vtkFXProjectorPass): the image blended over
// the picture where the visible surface is in front of the projector, inside
// its frustum and facing it. Positions are rebuilt in view coordinates
// (relative to the camera: precise at any world offset); the normal from the
// depths of the pixel's neighbours, each axis on the side whose depth changes
// less (a neighbour across a silhouette belongs to another surface).
in vec2 texCoord;
uniform sampler2D depthTexture;
uniform sampler2D image;
uniform mat4 inverseProjection; // NDC to view coordinates
uniform mat4 projectorFromView; // view coordinates to the projector's clip coordinates
uniform vec3 projectorVC;       // the projector's position in view coordinates
uniform ivec2 size;
uniform int modulate;
uniform int parallel;           // the camera's projection: the direction to the viewer is +z
uniform float intensity;
//VTK::Output::Dec

vec3 PositionAt(ivec2 p)
{
  float d = texelFetch(depthTexture, clamp(p, ivec2(0), size - 1), 0).r;
  vec4 ndc = vec4((vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0, d * 2.0 - 1.0, 1.0);
  vec4 v = inverseProjection * ndc;
  return v.xyz / v.w;
}

// the difference along one axis from the side that stays on this surface (or the only side
// inside the picture)
vec3 Along(ivec2 p, ivec2 step, vec3 P)
{
  bool back = all(greaterThanEqual(p - step, ivec2(0)));
  bool ahead = all(lessThan(p + step, size));
  vec3 forward = PositionAt(p + step) - P, backward = P - PositionAt(p - step);
  if (!back)
  {
    return forward;
  }
  if (!ahead)
  {
    return backward;
  }
  return abs(forward.z) < abs(backward.z) ? forward : backward;
}

void main()
{
  ivec2 p = clamp(ivec2(texCoord * vec2(size)), ivec2(0), size - 1);
  if (texelFetch(depthTexture, p, 0).r >= 1.0)
  {
    discard; // nothing drawn here
  }
  vec3 P = PositionAt(p);
  vec4 q = projectorFromView * vec4(P, 1.0);
  vec2 uv = q.xy / q.w * 0.5 + 0.5;
  if (!(q.w > 0.0) || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
  {
    discard; // behind the projector or outside its frustum (the book's w > 0 test)
  }
  vec3 N = cross(Along(p, ivec2(1, 0), P), Along(p, ivec2(0, 1), P));
  // the side seen from the camera (towards +z in view coordinates from P), then facing the
  // projector
  N = dot(N, parallel != 0 ? vec3(0.0, 0.0, 1.0) : -P) < 0.0 ? -N : N;
  if (!(dot(N, projectorVC - P) > 0.0))
  {
    discard; // the surface turns away from the projector
  }
  vec4 t = textureLod(image, uv, 0.0);
  float a = clamp(t.a * intensity, 0.0, 1e6);
  if (modulate != 0)
  {
    gl_FragData[0] = vec4(mix(vec3(1.0), t.rgb, min(a, 1.0)), 1.0); // blended: dst * src
  }
  else
  {
    gl_FragData[0] = vec4(t.rgb * a, 1.0); // blended: dst + src
  }
}
