//VTK::System::Dec
// vtkFXSphereImpostorMapper: each sphere's quad. Under perspective the eye
// sees the sphere (centre c at distance d, radius r) inside the cone tangent
// to it, which meets the plane through c facing the eye in a circle of
// radius r d / sqrt(d^2 - r^2) (larger than r: the outline is wider than the
// sphere); the quad is that circle's square. Under parallel projection the
// outline is the circle of radius r. With the eye inside the sphere the quad
// is the whole screen. The fragment shader casts the ray.
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
uniform mat4 VCDCMatrix;
uniform int cameraParallel;
in vec4 vertexVCVSOutput[];
in float radiusVCVSOutput[];
out vec4 vertexVCGSOutput; // a point of the quad in view coordinates (homogeneous)
out vec4 centerVCGSOutput; // the sphere: centre, radius
//VTK::Color::Dec

void main()
{
  int i = 0; // the input vertex, for VTK's per-vertex code
  vec3 c = vertexVCVSOutput[0].xyz / vertexVCVSOutput[0].w;
  float r = radiusVCVSOutput[0];
  // no sphere: radius 0, negative or not finite; a centre not finite
  if (!(r > 0.0) || isinf(r) || any(isnan(c)) || any(isinf(c)))
  {
    return;
  }
  float d = cameraParallel == 1 ? 0.0 : length(c);
  bool inside = cameraParallel != 1 && d <= r * (1.0 + 1e-6);
  // the quad's plane faces the eye (along the axis to the centre), or the
  // screen under parallel projection
  vec3 axis = cameraParallel == 1 || inside ? vec3(0.0, 0.0, 1.0) : c / d;
  vec3 u = abs(axis.y) < 0.9 ? normalize(cross(axis, vec3(0.0, 1.0, 0.0)))
                             : normalize(cross(axis, vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(axis, u);
  float h = cameraParallel == 1 ? r : r * d / sqrt(max(d * d - r * r, 1e-30 * d * d));
  mat4 unproject = inside ? inverse(VCDCMatrix) : mat4(1.0);
  for (int k = 0; k < 4; ++k)
  {
    vec2 corner = vec2(k == 1 || k == 3 ? 1.0 : -1.0, k >= 2 ? 1.0 : -1.0);
    if (inside)
    {
      // the whole screen; its view-space points on the far plane, homogeneous
      gl_Position = vec4(corner, 0.0, 1.0);
      vertexVCGSOutput = unproject * vec4(corner, 1.0, 1.0);
    }
    else
    {
      vec3 p = c + h * (corner.x * u + corner.y * v);
      gl_Position = VCDCMatrix * vec4(p, 1.0);
      vertexVCGSOutput = vec4(p, 1.0);
    }
    centerVCGSOutput = vec4(c, r);
    //VTK::Color::Impl
    EmitVertex();
  }
  EndPrimitive();
}
