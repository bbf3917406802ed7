// vtkfx weighted blended OIT: the weight functions of McGuire and Bavoil,
// "Weighted Blended Order-Independent Transparency", JCGT 2(2), 2013,
// equations 7 to 10. z is the view-space depth (distance along the view
// axis, positive), d the window-space depth in [0, 1]. The weights multiply
// alpha; weight 0 is w = 1 (an alpha-weighted average, VTK's own pass).
float vtkfxOITWeight(int function, float alpha, float z, float d)
{
  float a = abs(z);
  if (function == 7)
  {
    return alpha * max(1e-2, min(3e3, 10.0 / (1e-5 + pow(a / 5.0, 2.0) + pow(a / 200.0, 6.0))));
  }
  if (function == 8)
  {
    return alpha * max(1e-2, min(3e3, 10.0 / (1e-5 + pow(a / 10.0, 3.0) + pow(a / 200.0, 6.0))));
  }
  if (function == 9)
  {
    return alpha * max(1e-2, min(3e3, 0.03 / (1e-5 + pow(a / 200.0, 4.0))));
  }
  if (function == 10)
  {
    return alpha * max(1e-2, 3e3 * pow(1.0 - d, 3.0));
  }
  return 1.0;
}
