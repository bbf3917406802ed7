// vtkfx per-pixel lists, the append step (after vtkFXPerPixelListNodes.glsl in
// the translucent actors' fragment shaders): every visible fragment joins its
// pixel's list. Hidden fragments never reach it (early fragment tests against
// the opaque depth).
layout(early_fragment_tests) in;
layout(binding = 0, offset = 0) uniform atomic_uint vtkfxFragmentCount;

void vtkfxAppendFragment(vec4 color)
{
  // With multisampling, a pixel on the edge two triangles share runs the
  // shader for both: only the fragment that covers sample 0 joins the list,
  // as one fragment a surface would without multisampling.
  if ((gl_SampleMaskIn[0] & 1) == 0)
  {
    return;
  }
  // counted even when the pool is full: the count is the pool the frame needs
  uint index = atomicCounterIncrement(vtkfxFragmentCount);
  if (index < uint(vtkfxNodeCapacity))
  {
    uint previous = imageAtomicExchange(vtkfxHeads, ivec2(gl_FragCoord.xy) - vtkfxOrigin, index);
    vtkfxNodes[index].color = color;
    vtkfxNodes[index].link = uvec4(floatBitsToUint(gl_FragCoord.z), previous, 0u, 0u);
  }
}
