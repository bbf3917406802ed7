// vtkFXSphericalTextureEffect's fragment-shader function (derivatives exist there alone),
// guarded: two spherical textures on one actor declare it once.
#ifndef VTKFX_SPHERICAL_MIPMAPPED
#define VTKFX_SPHERICAL_MIPMAPPED
// The map at uv through its mipmaps, with the gradients of u taken across the date line
// without its jump (Tarini, "Cylindrical and Toroidal Parameterizations Without Vertex Seams",
// JGT 16(3), 2012): u jumps by 1 at longitude 180, fract(u) at longitude 0, so of the two
// derivatives the smaller is the one without a jump; the seam then samples the same level of
// detail as its neighbours instead of the coarsest one. Towards the poles a pixel spans ever
// more longitudes, and an isotropic filter sized by that would blur the latitudes too (a dark
// spot of the map's mean at the pole): the u gradient is weighed by cos(latitude), the
// footprint's true width on the sphere, so the level follows the latitudes' gradient there.
vec4 vtkfxSphericalMipmapped(sampler2D map, vec2 uv)
{
  vec2 dx = dFdx(uv), dy = dFdy(uv);
  float ux = dFdx(fract(uv.x)), uy = dFdy(fract(uv.x));
  float across = sin(3.14159265358979 * clamp(uv.y, 0.0, 1.0)); // cos(latitude)
  dx.x = (abs(ux) < abs(dx.x) ? ux : dx.x) * across;
  dy.x = (abs(uy) < abs(dy.x) ? uy : dy.x) * across;
  return textureGrad(map, uv, dx, dy);
}
#endif
