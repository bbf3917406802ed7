//VTK::System::Dec
// vtkfx screen-space outlines, step 4 of 4 (vtkFXOutlinePass): the distance
// to the nearest edge pixel, sqrt(min over dy of row(dy)^2 + dy^2), and the
// outline colour blended over the scene with the coverage of a line
// halfWidth wide on each side of the edge pixels' centres (one pixel of
// antialiasing).
in vec2 texCoord;
uniform sampler2D rows;
uniform ivec2 size;
uniform int radius;
uniform float halfWidth;
uniform vec4 color;
//VTK::Output::Dec

void main()
{
  ivec2 p = ivec2(texCoord * vec2(size)); // the texel this fragment covers
  float best = 1e30;
  for (int dy = -radius; dy <= radius; ++dy)
  {
    int y = p.y + dy;
    if (y >= 0 && y < size.y)
    {
      float h = texelFetch(rows, ivec2(p.x, y), 0).r;
      if (h < 1e29)
      {
        best = min(best, h * h + float(dy * dy));
      }
    }
  }
  float coverage = clamp(halfWidth + 0.5 - sqrt(best), 0.0, 1.0);
  if (!(coverage > 0.0))
  {
    discard;
  }
  gl_FragData[0] = vec4(color.rgb, color.a * coverage);
}
