//VTK::System::Dec
// vtkfx weighted blended OIT, final step: the weighted average colour over
// what is behind it, as premultiplied alpha (blend ONE, ONE_MINUS_SRC_ALPHA).
in vec2 texCoord;
uniform sampler2D accumulation; // rgb: sum of w a C; a: revealage, the product of (1 - a)
uniform sampler2D weights;      // r: sum of w a
//VTK::Output::Dec
void main()
{
  vec4 accum = texture(accumulation, texCoord);
  float weightSum = texture(weights, texCoord).r;
  float reveal = accum.a;
  if (reveal >= 1.0 || !(weightSum > 0.0))
  {
    discard; // no translucent fragment here
  }
  vec3 average = accum.rgb / weightSum;
  gl_FragData[0] = vec4(average * (1.0 - reveal), 1.0 - reveal);
}
