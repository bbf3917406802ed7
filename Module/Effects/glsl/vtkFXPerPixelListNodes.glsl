// vtkfx per-pixel lists (linked lists, Yang et al., "Real-Time
// Concurrent Linked List Construction on the GPU", EGSR 2010): the shared
// declarations.
// One node a translucent fragment: its straight (not premultiplied) colour,
// its window depth and the next node of its pixel's list.
struct vtkfxNode
{
  vec4 color;
  uvec4 link; // x: the depth's bits, y: the next node (z, w unused)
};
layout(std430, binding = 0) coherent buffer vtkfxNodeBuffer
{
  vtkfxNode vtkfxNodes[];
};
layout(binding = 0, r32ui) uniform coherent uimage2D vtkfxHeads; // 0xFFFFFFFF: empty
uniform int vtkfxNodeCapacity; // nodes in the buffer
uniform ivec2 vtkfxOrigin;     // the viewport's lower-left corner in the window
