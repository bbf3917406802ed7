//VTKFX::Section Declarations
uniform vec3 @P@lit;
uniform vec3 @P@unlit;
uniform float @P@threshold;
uniform vec3 @P@outline;
//VTKFX::Section RampDeclarations
uniform vec3 @P@ramp[@Colors@];
//VTKFX::Section BandDeclarations
uniform int @P@bands;
//VTKFX::Section NormalOutlineDeclarations
uniform float @P@litThickness;
uniform float @P@unlitThickness;
//VTKFX::Section LitDeclarations
uniform vec4 @P@specular;
uniform float @P@shininess;
//VTKFX::Section KeyLightDeclarations
uniform int @P@keyLight; // the light that picks the band
//VTKFX::Section Begin
  { // toon shading (book chapter 36)
    vec3 N = vtkfxNSeen;
    vec3 V = vtkfxV;
//VTKFX::Section KeyLight
    // every light's direction (the highlights), then the key light's for the band
@Lights@
    vec3 Lk = L0;
    float ak = a0;
    vec3 light0 = lightColor0;
@KeyLights@
    float nl = max(0.0, dot(N, Lk));
    float d = ak * nl;
//VTKFX::Section KeyLightChoice
    if (@P@keyLight == @I@) { Lk = L@I@; ak = a@I@; light0 = lightColor@I@; }
//VTKFX::Section NoLight
    float nl = 1.0, d = 1.0; // no light: everything lit
    vec3 light0 = vec3(1.0);
//VTKFX::Section RampBand
    // low priority: the diffuse band, a colour of the ramp
    vec3 c = @P@ramp[vtkfxToonBand(d, @P@threshold, @Colors@)];
//VTKFX::Section Band
    // low priority: the diffuse band, from unlit to lit
    int band = vtkfxToonBand(d, @P@threshold, @P@bands);
    vec3 c = mix(@P@unlit, light0 * @P@lit, float(band) / float(@P@bands - 1));
//VTKFX::Section Scalars
    c *= @Scalars@.rgb; // scalar colours kept
//VTKFX::Section NormalOutline
    // higher priority: the outline where the surface turns away from the viewer
    if (dot(V, N) < mix(@P@unlitThickness, @P@litThickness, nl))
      c = light0 * @P@outline;
//VTKFX::Section Highlight
    // highest priority: light @I@'s highlight, blended by the specular alpha
    if (vtkfxToonHighlight(N, V, L@I@, a@I@, @P@shininess))
      c = mix(c, lightColor@I@ * @P@specular.rgb, @P@specular.a);
//VTKFX::Section Hull
    if (vtkfxCopyVSOutput != 0) c = light0 * @P@outline; // the hull
//VTKFX::Section Edges
    c = mix(c, edgeColor, emix); // VTK's edges on top
//VTKFX::Section End
    gl_FragData[0] = vec4(c, opacity);
  }
//VTKFX::Section HullVertexDeclarations
uniform float @P@hullWidth;
uniform int @P@hullWorld;
//VTKFX::Section HullVertex
  { // toon: the inverted hull's vertex, pushed out along its normal by pixels
    // on screen or by world units (VC is world units: VTK's view transform is rigid)
    vec4 c = gl_Position;
    vec3 dMC = vtkfxMCFromVC * vtkfxN; // the unit normal as a model displacement
    vec4 e = MCDCMatrix * vec4(dMC, 0.0);
    vec4 h = c;
    if (@P@hullWorld != 0)
      h = c + @P@hullWidth * e;
    else
    {
      // the normal's direction on screen, in pixels
      vec2 s = (e.xy * c.w - c.xy * e.w) * vtkfxViewport;
      float l = length(s);
      if (l > 0.0 && !isinf(l) && c.w > 0.0)
        h.xy += s / l * (2.0 * @P@hullWidth / vtkfxViewport) * c.w;
    }
    bool finite = !any(isnan(h)) && !any(isinf(h));
    @P@hullVSOutput = (vtkfxHasN && finite) ? h : c;
  }
//VTKFX::Section HullGeometryDeclarations
uniform float @P@hullWidth;
//VTKFX::Section HullGeometry
      // only the copies whose faces are back faces (by the mesh's winding) are
      // emitted: the others are never rasterised
      if (j == 3)
      {
        vec4 h0 = @P@hullVSOutput[0], h1 = @P@hullVSOutput[1], h2 = @P@hullVSOutput[2];
        bool ahead = h0.w > 0.0 && h1.w > 0.0 && h2.w > 0.0; // else: let GL clip it
        vec2 a = h0.xy / h0.w, b = h1.xy / h1.w, c = h2.xy / h2.w;
        bool ccw = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
        if (!(@P@hullWidth > 0.0) || (ahead && ccw != (vtkfxMirrored != 0)))
          vtkfxDropCopy = true; // a front face of the hull: hidden, never drawn
      }
      gl_Position = @P@hullVSOutput[i];
//VTKFX::Section HullFragmentDeclarations
uniform float @P@hullWidth;
//VTKFX::Section HullFragment
  // toon: the hull's back faces only, and none at width 0 (it would fight the mesh)
  if (vtkfxCopyVSOutput != 0 && (vtkfxFront || !(@P@hullWidth > 0.0))) discard;
