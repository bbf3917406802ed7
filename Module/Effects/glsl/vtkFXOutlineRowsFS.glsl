//VTK::System::Dec
// vtkfx screen-space outlines, step 3 of 4 (vtkFXOutlinePass): for each
// pixel, the distance along its row to the nearest edge pixel within
// `radius`, or 1e30 (the first half of a separable Euclidean distance).
in vec2 texCoord;
uniform sampler2D edges;
uniform ivec2 size;
uniform int radius;
//VTK::Output::Dec

void main()
{
  ivec2 p = ivec2(texCoord * vec2(size)); // the texel this fragment covers
  float best = 1e30;
  for (int dx = -radius; dx <= radius; ++dx)
  {
    int x = p.x + dx;
    if (x >= 0 && x < size.x && texelFetch(edges, ivec2(x, p.y), 0).r > 0.5)
    {
      best = min(best, float(abs(dx)));
    }
  }
  gl_FragData[0] = vec4(best);
}
