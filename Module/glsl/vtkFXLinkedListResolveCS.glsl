// vtkfx exact OIT, resolve (a compute shader; vtkFXOrderIndependentPass puts
// "#version 430 core" before this text): sort each pixel's fragments by depth
// and composite them front to back into a premultiplied-alpha image.
layout(local_size_x = 8, local_size_y = 8) in;
//VTKFX::Nodes
layout(binding = 1, rgba32f) uniform writeonly image2D vtkfxResult;
layout(binding = 0, offset = 4) uniform atomic_uint vtkfxPixelsOverLimit;
uniform ivec2 vtkfxViewportSize;

// The sort limit: deeper pixels composite their nearest VTKFX_MAX_LAYERS
// fragments in order and the others behind them as their alpha-weighted
// average (and are counted).
#define VTKFX_MAX_LAYERS 128

// (depth, index) order: a total order, so equal depths sort the same way
// every frame.
bool vtkfxAfter(float depth, uint index, float lastDepth, uint lastIndex)
{
  return depth > lastDepth || (depth == lastDepth && index > lastIndex);
}

void main()
{
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, vtkfxViewportSize)))
  {
    return;
  }
  uint head = imageLoad(vtkfxHeads, pixel).r;
  if (head == 0xFFFFFFFFu)
  {
    imageStore(vtkfxResult, pixel, vec4(0.0)); // no translucent fragment here
    return;
  }
  uint capacity = uint(vtkfxNodeCapacity);
  // Selection by repeated traversal: no local array to sort.
  vec3 colour = vec3(0.0);
  float through = 1.0;
  float lastDepth = -1.0;
  uint lastIndex = 0u;
  int layers = 0;
  for (; layers < VTKFX_MAX_LAYERS; ++layers)
  {
    float bestDepth = 2.0;
    uint best = 0xFFFFFFFFu;
    uint index = head;
    for (uint guard = 0u; index != 0xFFFFFFFFu && index < capacity && guard < capacity; ++guard)
    {
      float z = uintBitsToFloat(vtkfxNodes[index].link.x);
      if (vtkfxAfter(z, index, lastDepth, lastIndex) &&
        (best == 0xFFFFFFFFu || !vtkfxAfter(z, index, bestDepth, best)))
      {
        bestDepth = z;
        best = index;
      }
      index = vtkfxNodes[index].link.y;
    }
    if (best == 0xFFFFFFFFu)
    {
      break; // every fragment is composited
    }
    vec4 c = vtkfxNodes[best].color;
    colour += through * c.a * c.rgb;
    through *= 1.0 - c.a;
    lastDepth = bestDepth;
    lastIndex = best;
  }
  if (layers == VTKFX_MAX_LAYERS)
  {
    // the rest, behind the last composited fragment, as their weighted average
    vec3 restColour = vec3(0.0);
    float restAlpha = 0.0, restThrough = 1.0;
    uint index = head;
    for (uint guard = 0u; index != 0xFFFFFFFFu && index < capacity && guard < capacity; ++guard)
    {
      if (vtkfxAfter(uintBitsToFloat(vtkfxNodes[index].link.x), index, lastDepth, lastIndex))
      {
        vec4 c = vtkfxNodes[index].color;
        restColour += c.a * c.rgb;
        restAlpha += c.a;
        restThrough *= 1.0 - c.a;
      }
      index = vtkfxNodes[index].link.y;
    }
    if (restAlpha > 0.0)
    {
      atomicCounterIncrement(vtkfxPixelsOverLimit);
      colour += through * (restColour / restAlpha) * (1.0 - restThrough);
      through *= restThrough;
    }
  }
  imageStore(vtkfxResult, pixel, vec4(colour, 1.0 - through));
}
