// vtkfx translucent bodies (chapter 34 of the Wikibook "GLSL
// Programming/Unity", and beyond it the path length through the body):
// the values each fragment of a body contributes while
// vtkFXBodyThicknessPass measures it, and the opacity it takes after.

// Distance from the eye along the view ray to a view-space point: the
// length under perspective (every ray leaves the eye), the depth under
// parallel projection (every ray runs along -z). Differences of it along one
// ray are path lengths.
float vtkfxBodyDistance(vec3 positionVC, int parallel)
{
  return parallel != 0 ? -positionVC.z : length(positionVC);
}

// What a fragment at distance d adds to the measurement (blended additively,
// mode 2, or by maximum, mode 1): the exact method sums signed distances and
// signed crossings (an entry, a front face, subtracts its distance and
// counts +1; an exit adds it and counts -1), so that every entry/exit pair
// along the ray contributes exit - entry; the two-depth method keeps the
// nearest entry (as -d) and the farthest exit.
vec4 vtkfxBodyCrossing(int mode, bool front, float d)
{
  if (mode == 2)
  {
    return front ? vec4(-d, 1.0, 0.0, 0.0) : vec4(d, -1.0, 0.0, 0.0);
  }
  return front ? vec4(-d, -3.0e38, 1.0, 0.0) : vec4(-3.0e38, d, 0.0, 1.0);
}

// Beer-Lambert: the opacity of a path of length t in a medium of extinction
// coefficient sigma, 1 - exp(-sigma t), from 0 (no path, or sigma 0) to 1.
float vtkfxBodyOpacity(float sigma, float t)
{
  return 1.0 - exp(-max(sigma * t, 0.0));
}
