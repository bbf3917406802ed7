// vtkfx Fresnel highlights (chapter 31 of the Wikibook "GLSL
// Programming/Unity"): the reflectance of a dielectric of relative refractive
// index n >= 1 for unpolarized light arriving at cos(angle) c from outside.
// Both are finite for every c and n >= 1.

// Schlick's approximation ("An Inexpensive BRDF Model for Physically-based
// Rendering", Computer Graphics Forum 13(3), 1994), with the reflectance at
// normal incidence f0 = ((n - 1) / (n + 1))^2.
float vtkfxFresnelSchlick(float c, float n)
{
  float r = (n - 1.0) / (n + 1.0);
  float f0 = r * r;
  float m = 1.0 - clamp(c, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

// The Fresnel equations, the mean of the s and p reflectances, written with
// g = sqrt(n^2 - 1 + c^2) (Cook and Torrance, "A Reflectance Model for
// Computer Graphics", ACM TOG 1(1), 1982). g + c is zero only for n = 1 at
// grazing incidence, where there is no interface and nothing is reflected.
float vtkfxFresnelExact(float c, float n)
{
  c = clamp(c, 0.0, 1.0);
  float g = sqrt(max(n * n - 1.0 + c * c, 0.0));
  if (!(g + c > 0.0))
  {
    return 0.0;
  }
  float a = (g - c) / (g + c);
  float b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return 0.5 * a * a * (1.0 + b * b);
}
