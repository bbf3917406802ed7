// vtkfx silhouette enhancement (GLSL Programming/Unity, chapter 9; Kraus 2005).
//
// alpha' = min(1, alpha / |V.N|^p), written so that no value is divided by
// zero (GLSL leaves that undefined):
// - alpha <= 0 (or NaN) gives 0: a material that is not there stays absent;
// - p == 0 gives |V.N|^0 = 1, also at V.N = 0 (pow(0, 0) is undefined);
// - |V.N|^p <= alpha gives 1 (this covers V.N = 0 and underflow of a large p);
// - otherwise |V.N|^p > alpha > 0, and the division is safe and below 1.
float vtkfxSilhouetteOpacity(float alpha, float vDotN, float p)
{
  if (!(alpha > 0.0))
  {
    return 0.0;
  }
  float a = min(alpha, 1.0);
  float d = min(abs(vDotN), 1.0);
  // p = 1 (the physical model) skips pow: p is a uniform, so the branch is coherent
  float dp = (p == 1.0) ? d : ((p == 0.0) ? 1.0 : pow(d, p));
  return (dp <= a) ? 1.0 : a / dp;
}

// The same for p = 1 (the physical model), without pow: GPUs skip a branch
// on a uniform, llvmpipe evaluates both sides of it on every fragment.
float vtkfxSilhouetteOpacity(float alpha, float vDotN)
{
  if (!(alpha > 0.0))
  {
    return 0.0;
  }
  float a = min(alpha, 1.0);
  float d = min(abs(vDotN), 1.0);
  return (d <= a) ? 1.0 : a / d;
}
