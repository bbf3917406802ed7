// vtkfx weighted blended OIT, the frame's error bound (a compute shader;
// vtkFXWeightedBlendPass puts "#version 430 core" before this text): the
// largest (1 - prod(1 - a)) (max C - min C) over the area's pixels and the
// colour channels, the bound on the weighted composite's difference from the
// sorted one (vtkFXWeightedBlendPass::GetLastErrorBound).
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform readonly image2D vtkfxAccumulation; // a: prod(1 - a)
layout(binding = 1, rgba32f) uniform readonly image2D vtkfxHighest;      // max r, g, b
layout(binding = 2, rgba32f) uniform readonly image2D vtkfxLowest;       // max -r, -g, -b
// non-negative floats order as their bits do; NaN's bits exceed every finite
// bound's, so a NaN colour reads back as no bound at all
layout(std430, binding = 0) buffer vtkfxBoundBuffer
{
  uint vtkfxBound;
};
uniform ivec2 vtkfxViewportSize;

void main()
{
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, vtkfxViewportSize)))
  {
    return;
  }
  float through = imageLoad(vtkfxAccumulation, pixel).a;
  if (through >= 1.0)
  {
    return; // no layer with alpha above 0 here: both composites are the background
  }
  vec3 range = imageLoad(vtkfxHighest, pixel).rgb + imageLoad(vtkfxLowest, pixel).rgb;
  float bound = (1.0 - through) * max(range.r, max(range.g, range.b));
  if (!(bound <= 0.0))
  {
    atomicMax(vtkfxBound, floatBitsToUint(bound));
  }
}
