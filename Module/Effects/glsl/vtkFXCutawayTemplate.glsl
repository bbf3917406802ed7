//VTKFX::Section Declarations
uniform int @P@culling;
//VTKFX::Section CutterDeclarations
uniform int @P@active; // 0: a cutter is singular, draw uncut
//VTKFX::Section CutterFrame
uniform mat4 @P@m@K@; // view coordinates to cutter @K@'s frame
uniform vec4 @P@a@K@;
//VTKFX::Section BoxCorner
uniform vec4 @P@b@K@;
//VTKFX::Section Begin
  { // cutaway (book chapter 6)
    if ((@P@culling == 1 && !vtkfxFront) || (@P@culling == 2 && vtkfxFront))
      @Remove@
//VTKFX::Section Position
    // distances in each cutter's frame, positive inside its region; with the
    // margin, a point on the boundary is kept whether or not the region is inverted
    vec3 cutP = @Position@;
//VTKFX::Section PlaneDistance
    vec3 q@K@ = (@P@m@K@ * vec4(cutP, 1.0)).xyz;
    float s@K@ = vtkfxCutPlane(q@K@, @P@a@K@)@Margin@vtkfxCutTolerance(q@K@, vtkfxCutPlaneSize(@P@a@K@));
//VTKFX::Section SphereDistance
    vec3 q@K@ = (@P@m@K@ * vec4(cutP, 1.0)).xyz;
    float s@K@ = vtkfxCutSphere(q@K@, @P@a@K@)@Margin@vtkfxCutTolerance(q@K@, @P@a@K@.w);
//VTKFX::Section BoxDistance
    vec3 q@K@ = (@P@m@K@ * vec4(cutP, 1.0)).xyz;
    float s@K@ = vtkfxCutBox(q@K@, @P@a@K@.xyz, @P@b@K@.xyz)@Margin@vtkfxCutTolerance(q@K@, length(@P@b@K@.xyz - @P@a@K@.xyz));
//VTKFX::Section Region
    float region = @Region@; // > 0: inside the cutters' region
    if (@P@active != 0 && region @Cut@ 0.0)
      @Remove@
//VTKFX::Section Measured
    if (vtkfxMeasuring != 0)
    { // the share of the ray from the eye to here cut away
      vec3 O = (cameraParallel == 1) ? vec3(cutP.xy, 0.0) : vec3(0.0);
      vtkfxPathCut = min(1.0, vtkfxPathCut + @P@cutFraction(O, cutP - O));
    }
//VTKFX::Section End
  }
//VTKFX::Section PlaneInterval
    vec3 o@K@ = (@P@m@K@ * vec4(O, 1.0)).xyz, d@K@ = (@P@m@K@ * vec4(D, 0.0)).xyz;
    vec2 I@K@ = vtkfxPlaneInterval(o@K@, d@K@, @P@a@K@);
//VTKFX::Section SphereInterval
    vec3 o@K@ = (@P@m@K@ * vec4(O, 1.0)).xyz, d@K@ = (@P@m@K@ * vec4(D, 0.0)).xyz;
    vec2 I@K@ = vtkfxSphereInterval(o@K@, d@K@, @P@a@K@);
//VTKFX::Section BoxInterval
    vec3 o@K@ = (@P@m@K@ * vec4(O, 1.0)).xyz, d@K@ = (@P@m@K@ * vec4(D, 0.0)).xyz;
    vec2 I@K@ = vtkfxBoxInterval(o@K@, d@K@, @P@a@K@.xyz, @P@b@K@.xyz);
//VTKFX::Section NoCutFraction
float @P@cutFraction(vec3 O, vec3 D)
{
  return 0.0; // no cutter, nothing cut
}
//VTKFX::Section CutFraction
// the share of the segment O + t D, t in [0, 1], that the cutaway removes
float @P@cutFraction(vec3 O, vec3 D)
{
  if (@P@active == 0)
  {
    return 0.0;
  }
@Intervals@
@Inside@
  return @Kept@;
}
//VTKFX::Section UnionInside
  // the measure of the union of the intervals: sorted by their start, swept
  vec2 J[@N@] = vec2[@N@](@Clamped@);
  for (int i = 0; i < @N@; ++i)
  {
    for (int j = i + 1; j < @N@; ++j)
    {
      if (J[j].x < J[i].x)
      {
        vec2 s = J[i];
        J[i] = J[j];
        J[j] = s;
      }
    }
  }
  float inside = 0.0, reach = 0.0;
  for (int i = 0; i < @N@; ++i)
  {
    float from = max(J[i].x, reach);
    if (J[i].y > from)
    {
      inside += J[i].y - from;
      reach = J[i].y;
    }
  }
//VTKFX::Section IntersectionInside
  // one convex region: [latest start, earliest end]
  vec2 J = clamp(vec2(@Start@, @Stop@), 0.0, 1.0);
  float inside = max(0.0, J.y - J.x);
//VTKFX::Section CapDeclarations
uniform int @P@capping; // the mesh is closed
uniform vec3 @P@capColor;
uniform float @P@capHatch;
uniform float @P@ka;
uniform float @P@kd;
//VTKFX::Section Cap
  if (@P@active != 0 && @P@capping != 0 && !vtkfxFront)
  { // cutaway cap: a back face of the closed surface, seen through the cut,
    // becomes the point where the view ray last crossed into the kept part
    vec3 P = @Position@;
    vec3 O = (cameraParallel == 1) ? vec3(P.xy, 0.0) : vec3(0.0); // the eye
    vec3 D = P - O; // the view ray O + t D reaches P at t = 1
@Intervals@
    // t: the last boundary of the cut region before P, from cutter k
    float t = -1e30;
    int k = -1;
@LastBoundary@
    if (k >= 0 && t > 0.0 && t < 1.0)
    {
      vec3 Q = O + t * D;
      vec3 n = vec3(0.0, 0.0, 1.0);
@Normals@
      if (!vtkfxSafeNormalize(n)) n = vec3(0.0, 0.0, 1.0);
      if (dot(n, vtkfxV) < 0.0) n = -n; // facing the viewer
@Color@
      if (@P@capHatch > 0.0 && fract((gl_FragCoord.x + gl_FragCoord.y) / @P@capHatch) < min(1.0, 1.5 / @P@capHatch))
        c *= 0.35; // hatching
      gl_FragData[0] = vec4(c, opacity);
@Entry@
    }
  }
//VTKFX::Section PathEntry
      vtkfxPathEntry = true; // the ray enters the kept part here
//VTKFX::Section UnionBoundary
    if (I@K@.x <= I@K@.y && I@K@.y <= 1.0 && I@K@.y > t) { t = I@K@.y; k = @K@; }
//VTKFX::Section IntersectionBegin
    // one convex region: [max in, min out]
    float tin = -1e30;
//VTKFX::Section IntersectionBoundary
    tin = max(tin, I@K@.x);
    if (I@K@.y < t || k < 0) { t = I@K@.y; k = @K@; }
//VTKFX::Section IntersectionEnd
    if (tin > t || t > 1.0) k = -1;
//VTKFX::Section InvertedBegin
    // P is inside the kept region: t is where its stretch of the ray begins
    t = 1.0;
//VTKFX::Section InvertedUnionBoundary
    if (I@K@.x < t && I@K@.y >= t) { t = I@K@.x; k = @K@; }
//VTKFX::Section InvertedIntersectionBoundary
    if (k < 0 || I@K@.x > t) { t = I@K@.x; k = @K@; }
//VTKFX::Section InvertedIntersectionEnd
    if (t >= 1.0) k = -1;
//VTKFX::Section Normal
      if (k == @K@)
      {
        vec3 q = (@P@m@K@ * vec4(Q, 1.0)).xyz;
@Gradient@
        // a normal of the cutter's frame to view coordinates: the transpose
        // of the view-to-frame map
        n = transpose(mat3(@P@m@K@)) * g;
      }
//VTKFX::Section PlaneGradient
        vec3 g = @P@a@K@.xyz;
//VTKFX::Section SphereGradient
        vec3 g = q - @P@a@K@.xyz;
//VTKFX::Section BoxGradient
        vec3 g = vtkfxBoxNormal(q, @P@a@K@.xyz, @P@b@K@.xyz);
//VTKFX::Section CapLit
      vec3 light = vec3(@P@ka);
@Lights@
      vec3 c = @P@capColor * light;
//VTKFX::Section CapLight
      {
@Vector@
        light += @P@kd * a * max(0.0, dot(n, L)) * lightColor@I@;
      }
//VTKFX::Section CapUnlit
      vec3 c = @P@capColor;
