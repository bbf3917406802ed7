// vtkfx per-pixel lists, resolve (a compute shader; vtkFXPerPixelListPass puts
// "#version 430 core" before this text): sort each pixel's fragments by depth
// and composite them front to back into a premultiplied-alpha image.
layout(local_size_x = 8, local_size_y = 8) in;
//VTKFX::Nodes
layout(binding = 1, rgba32f) uniform writeonly image2D vtkfxResult;
layout(binding = 0, offset = 4) uniform atomic_uint vtkfxPixelsOverLimit;
layout(binding = 0, offset = 8) uniform atomic_uint vtkfxPixelsSorted;
// the frame's statistics that need more than a count
layout(std430, binding = 1) buffer vtkfxStatisticsBuffer
{
  uint vtkfxDeepestPixel; // the longest list
  // the bound weighted blending would have here (vtkFXWeightedBlendPass::
  // GetLastErrorBound): the largest (1 - prod(1 - a)) (max C - min C), as its
  // bits (non-negative floats order as their bits do)
  uint vtkfxWeightedBound;
};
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

// The pixel this invocation resolves and the head of its list; false where
// there is nothing to sort (outside the area; no fragment: the result cleared).
bool vtkfxPixelHead(out ivec2 pixel, out uint head)
{
  pixel = ivec2(gl_GlobalInvocationID.xy);
  head = 0xFFFFFFFFu;
  if (any(greaterThanEqual(pixel, vtkfxViewportSize)))
  {
    return false;
  }
  head = imageLoad(vtkfxHeads, pixel).r;
  if (head == 0xFFFFFFFFu)
  {
    imageStore(vtkfxResult, pixel, vec4(0.0)); // no translucent fragment here
    return false;
  }
  return true;
}

// The colour range of the layers that show (alpha above 0), for weighted
// blending's bound.
void vtkfxWiden(vec4 c, inout vec3 highest, inout vec3 lowest)
{
  if (c.a > 0.0)
  {
    highest = max(highest, c.rgb);
    lowest = min(lowest, c.rgb);
  }
}

// One more layer behind what is composited so far, front to back.
void vtkfxOver(vec4 c, inout vec3 colour, inout float through, inout vec3 highest, inout vec3 lowest)
{
  colour += through * c.a * c.rgb;
  through *= 1.0 - c.a;
  vtkfxWiden(c, highest, lowest);
}

// Both composites end here: the colour over what is behind as premultiplied
// alpha, and weighted blending's bound on the pixel.
void vtkfxStore(ivec2 pixel, vec3 colour, float through, vec3 highest, vec3 lowest)
{
  if (through < 1.0) // prod(1 - a) over every layer
  {
    vec3 range = highest - lowest;
    float bound = (1.0 - through) * max(range.r, max(range.g, range.b));
    if (!(bound <= 0.0))
    {
      atomicMax(vtkfxWeightedBound, floatBitsToUint(bound));
    }
  }
  imageStore(vtkfxResult, pixel, vec4(colour, 1.0 - through));
}

#ifdef VTKFX_SELECT
// Shallow lists (VTKFX_MAX_LAYERS at most, 4): no local arrays (llvmpipe keeps
// them in memory, lane by lane), the nearest fragment after the last one
// found by walking the list again, as many times as it is long. The same
// (depth, index) order and the same sums as the sort below: the same values.
// A deeper pixel is counted over the limit and left for the sort.
void main()
{
  ivec2 pixel;
  uint head;
  if (!vtkfxPixelHead(pixel, head))
  {
    return;
  }
  uint capacity = uint(vtkfxNodeCapacity);
  uint length = 0u;
  for (uint index = head, guard = 0u; index != 0xFFFFFFFFu && index < capacity && guard < capacity;
       ++guard)
  {
    ++length;
    index = vtkfxNodes[index].link.y;
  }
  atomicCounterIncrement(vtkfxPixelsSorted);
  atomicMax(vtkfxDeepestPixel, length);
  if (length > uint(VTKFX_MAX_LAYERS))
  {
    atomicCounterIncrement(vtkfxPixelsOverLimit); // sorted again, with arrays
    return;
  }
  vec3 colour = vec3(0.0);
  float through = 1.0;
  vec3 highest = vec3(-3.0e38), lowest = vec3(3.0e38); // the colours of layers that show
  float lastDepth = 0.0;
  uint last = 0xFFFFFFFFu; // none yet
  for (uint k = 0u; k < length; ++k)
  {
    float bestDepth = 0.0;
    uint best = 0xFFFFFFFFu;
    uint index = head;
    for (uint i = 0u; i < length; ++i)
    {
      float z = uintBitsToFloat(vtkfxNodes[index].link.x);
      bool later = last == 0xFFFFFFFFu || vtkfxAfter(z, index, lastDepth, last);
      if (later && (best == 0xFFFFFFFFu || vtkfxAfter(bestDepth, best, z, index)))
      {
        bestDepth = z;
        best = index;
      }
      index = vtkfxNodes[index].link.y;
    }
    vec4 c = vtkfxNodes[best].color;
    vtkfxOver(c, colour, through, highest, lowest);
    lastDepth = bestDepth;
    last = best;
  }
  vtkfxStore(pixel, colour, through, highest, lowest);
}
#else
void main()
{
  ivec2 pixel;
  uint head;
  if (!vtkfxPixelHead(pixel, head))
  {
    return;
  }
  uint capacity = uint(vtkfxNodeCapacity);
  // Gather the nearest VTKFX_MAX_LAYERS fragments into local arrays, kept
  // sorted by (depth, index) by insertion; the others are averaged behind.
  float depths[VTKFX_MAX_LAYERS];
  uint nodes[VTKFX_MAX_LAYERS];
  int n = 0;
  vec3 restColour = vec3(0.0);
  vec3 highest = vec3(-3.0e38), lowest = vec3(3.0e38); // the colours of layers that show
  float restAlpha = 0.0, restThrough = 1.0;
  uint index = head;
  uint length = 0u;
  for (uint guard = 0u; index != 0xFFFFFFFFu && index < capacity && guard < capacity; ++guard)
  {
    float z = uintBitsToFloat(vtkfxNodes[index].link.x);
    uint next = vtkfxNodes[index].link.y;
    uint node = index;
    ++length;
    if (n == VTKFX_MAX_LAYERS)
    {
      // the farther of this fragment and the farthest kept one joins the rest
      bool farther = !vtkfxAfter(depths[n - 1], nodes[n - 1], z, node);
      uint rest = farther ? node : nodes[n - 1];
      vec4 c = vtkfxNodes[rest].color;
      vtkfxWiden(c, highest, lowest);
      restColour += c.a * c.rgb;
      restAlpha += c.a;
      restThrough *= 1.0 - c.a;
      if (farther)
      {
        index = next;
        continue;
      }
      --n;
    }
    int k = n;
    while (k > 0 && vtkfxAfter(depths[k - 1], nodes[k - 1], z, node))
    {
      depths[k] = depths[k - 1];
      nodes[k] = nodes[k - 1];
      --k;
    }
    depths[k] = z;
    nodes[k] = node;
    ++n;
    index = next;
  }
  atomicCounterIncrement(vtkfxPixelsSorted);
  atomicMax(vtkfxDeepestPixel, length);
  vec3 colour = vec3(0.0);
  float through = 1.0;
  for (int k = 0; k < n; ++k)
  {
    vec4 c = vtkfxNodes[nodes[k]].color;
    vtkfxOver(c, colour, through, highest, lowest);
  }
  if (restAlpha > 0.0)
  {
    atomicCounterIncrement(vtkfxPixelsOverLimit);
    colour += through * (restColour / restAlpha) * (1.0 - restThrough);
    through *= restThrough;
  }
  vtkfxStore(pixel, colour, through, highest, lowest);
}
#endif
