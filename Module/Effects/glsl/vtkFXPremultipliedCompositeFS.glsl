//VTK::System::Dec
// vtkfx OIT: composites a premultiplied-alpha texture over what is drawn
// (blend ONE, ONE_MINUS_SRC_ALPHA).
in vec2 texCoord;
uniform sampler2D accumulation; // the sorted composite, premultiplied
//VTK::Output::Dec
void main()
{
  vec4 c = texture(accumulation, texCoord);
  if (c.a <= 0.0 && c.r + c.g + c.b <= 0.0)
  {
    discard; // no translucent fragment here
  }
  gl_FragData[0] = c;
}
