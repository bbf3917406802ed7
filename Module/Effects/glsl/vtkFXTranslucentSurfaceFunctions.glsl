// vtkfx translucent surfaces (chapter 33 of the Wikibook "GLSL
// Programming/Unity"): light transmitted through a thin surface from its
// other side. Uses vtkfxSpecularFactor (vtkFXCommonFunctions.glsl).

// Adds one light's transmitted light at a point of unit normal N (towards the
// side seen) with unit direction to the viewer V: L is the unit direction to
// the light, a its attenuation and C its colour. A light behind the surface
// (L.N <= 0) gives diffuse translucency max(0, L.(-N)) to dt and
// forward-scattered translucency max(0, -L.V)^sharpness to ft.
void vtkfxAddTranslucency(
  vec3 N, vec3 V, vec3 L, float a, vec3 C, float sharpness, inout vec3 dt, inout vec3 ft)
{
  float nl = dot(N, L);
  if (nl <= 0.0)
  {
    dt += a * (-nl) * C;
    ft += a * vtkfxSpecularFactor(max(0.0, -dot(L, V)), sharpness) * C;
  }
}
