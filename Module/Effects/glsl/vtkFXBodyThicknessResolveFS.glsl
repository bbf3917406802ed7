//VTK::System::Dec
// vtkFXBodyThicknessPass: one body's measurement, resolved per pixel into
// (t, front, back, 0) - t the path length inside the body along the pixel's
// ray, front and back the numbers of the body's front and back fragments
// there - or, for the book's mode, (backlight, 0).
in vec2 texCoord;
uniform sampler2D accumulation; // the crossings (vtkfxBodyCrossing)
uniform sampler2D counts;       // front + 1024 back fragments
uniform sampler2D opaqueDepth;  // the window depth of the opaque scene
uniform mat4 inverseProjection; // normalized device to view coordinates
uniform int mode;               // 0 book, 1 two depths, 2 exact
uniform int parallel;
//VTK::Output::Dec
// the share of the ray O + t D, t in [0, 1], that the body's cutaways remove
//VTK::CutFraction::Dec

// The distance along the ray, from the eye, to the point at a window depth
// (as the body's fragments measure it: only what the cutaways keep).
float RayDistance(vec2 ndc, float windowDepth)
{
  vec4 p = inverseProjection * vec4(ndc, 2.0 * windowDepth - 1.0, 1.0);
  vec3 v = p.xyz / p.w;
  vec3 eye = parallel != 0 ? vec3(v.xy, 0.0) : vec3(0.0);
  return (parallel != 0 ? -v.z : length(v)) * (1.0 - CutFraction(eye, v - eye));
}

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 a = texelFetch(accumulation, pixel, 0);
  if (mode == 0)
  {
    gl_FragData[0] = vec4(a.rgb, 0.0);
    return;
  }
  float count = texelFetch(counts, pixel, 0).r;
  float back = floor(count / 1024.0), front = count - 1024.0 * back;
  if (count < 0.5)
  {
    gl_FragData[0] = vec4(0.0); // no fragment of the body here
    return;
  }
  vec2 ndc = 2.0 * texCoord - 1.0;
  // where a path that starts before the near plane starts, and where one
  // that goes on behind the opaque scene (or the far plane) stops being seen
  float start = RayDistance(ndc, 0.0);
  float end = RayDistance(ndc, texelFetch(opaqueDepth, pixel, 0).r);
  float t;
  if (mode == 2)
  {
    // more entries than exits: paths open at the end; more exits: paths
    // that began before the near plane
    float open = a.g;
    t = a.r + open * (open > 0.0 ? end : start);
  }
  else
  {
    float entry = a.b > 0.5 ? -a.r : start;
    float exit = a.a > 0.5 ? a.g : end;
    t = exit - entry;
  }
  gl_FragData[0] = vec4(max(t, 0.0), front, back, 0.0);
}
