//VTK::System::Dec
// vtkfx: the geometry shader vtkFXEffectStack adds when an effect draws a copy
// of every triangle (vtkFXEffect::GetDrawsTriangleCopy). The VTK tags are the
// ones of VTK 9.1's own geometry shader templates, so that the mapper passes
// its values (colours, normals, positions, texture coordinates, clip
// distances, picking ids) through as it does for its wide lines; vtkfx's
// values come through //VTKFX tags. The mesh's triangle is emitted first,
// then the copy, whose vertex positions the effects' code sets. The copy's code
// drops a copy by setting vtkfxDropCopy, never by break or return: Mesa 25's
// llvmpipe (Debian 13) loses every vertex of a draw in which some invocations
// leave an emitting loop early (Mesa 22.3 does not).
//VTK::PositionVC::Dec
//VTK::PrimID::Dec
//VTK::Color::Dec
//VTK::Normal::Dec
//VTK::Light::Dec
//VTK::TCoord::Dec
//VTK::Picking::Dec
//VTK::DepthPeeling::Dec
//VTK::Clip::Dec
//VTK::Output::Dec
layout(triangles) in;
layout(triangle_strip, max_vertices = 6) out;
flat out int vtkfxCopyGSOutput; // 1 on the copy
void main()
{
  //VTK::Normal::Start
  bool vtkfxDropCopy = false; // set by the copy's code: its vertices are not emitted
  for (int j = 0; j < 6; j++)
  {
    int i = j % 3;
    //VTK::PrimID::Impl
    //VTK::Clip::Impl
    //VTK::Color::Impl
    //VTK::Normal::Impl
    //VTK::Light::Impl
    //VTK::TCoord::Impl
    //VTK::DepthPeeling::Impl
    //VTK::Picking::Impl
    //VTK::PositionVC::Impl
    vtkfxCopyGSOutput = j / 3;
    gl_Position = gl_in[i].gl_Position;
    if (j >= 3)
    {
      //VTKFX::CopyImpl
    }
    if (!vtkfxDropCopy)
    {
      EmitVertex();
    }
    if (j == 2)
    {
      EndPrimitive();
    }
  }
  EndPrimitive();
}
