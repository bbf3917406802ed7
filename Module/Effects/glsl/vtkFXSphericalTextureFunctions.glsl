// vtkFXSphericalTextureEffect (book chapters 16 and 17): an equirectangular map read by the
// direction from the actor's centre, computed per pixel.

// The map's coordinates of direction d, given in the map's frame (x towards longitude 0, z
// towards the north pole), as vtkTexturedSphereSource lays them out: u = longitude / 2 pi
// (the texture repeats in u, so [-0.5, 0.5] is the map's whole width), v = 0.5 + latitude / pi
// (0 at the south pole, 1 at the north). atan(z, r) keeps the latitude exact at the poles,
// where asin(z / |d|) loses it. The centre itself, and a direction that is not finite, read the
// equator at longitude 0 (NaN tested by name: Mesa 26 does not keep comparisons with NaN false).
vec2 vtkfxSphericalCoordinates(vec3 d)
{
  if (any(isnan(d)) || any(isinf(d)))
  {
    d = vec3(1.0, 0.0, 0.0);
  }
  float r = length(d.xy);
  float longitude = r > 0.0 ? atan(d.y, d.x) : 0.0;
  float latitude = (r > 0.0 || d.z != 0.0) ? atan(d.z, r) : 0.0;
  return vec2(longitude * 0.15915494309189535, 0.5 + latitude * 0.31830988618379067);
}
