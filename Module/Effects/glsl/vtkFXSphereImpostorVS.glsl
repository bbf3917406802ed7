//VTK::System::Dec
// vtkFXSphereImpostorMapper: one vertex per sphere, its centre and radius in
// view coordinates; the geometry shader makes the quad that covers it.
in vec4 vertexMC;
in float radiusMC;
uniform mat4 MCVCMatrix;        // VBO shift and scale included
uniform float vtkfxRadiusScale; // model to view units: the actor's scale
out vec4 vertexVCVSOutput;
out float radiusVCVSOutput;
//VTK::Color::Dec

void main()
{
  //VTK::Color::Impl
  vertexVCVSOutput = MCVCMatrix * vertexMC;
  radiusVCVSOutput = radiusMC * vtkfxRadiusScale;
}
