// vtkfx skylight: hemisphere lighting (chapter 32 of the Wikibook "GLSL
// Programming/Unity"). Used in the vertex and the fragment shader.

// The fraction of the irradiance of the whole sky that the upper hemisphere
// gives a surface of unit normal N, for the unit up direction U:
// (1 + U.N) / 2. Exact for a uniform hemisphere (the sky view factor of a
// tilted plane); the lower hemisphere gives the rest. Clamped, so a normal
// that is not quite unit stays in [0, 1].
float vtkfxSkyFraction(vec3 N, vec3 up)
{
  return 0.5 + 0.5 * clamp(dot(N, up), -1.0, 1.0);
}

// The light of both hemispheres at a surface whose upper fraction is w.
vec3 vtkfxSkylight(float w, vec3 upper, vec3 lower)
{
  return mix(lower, upper, w);
}
