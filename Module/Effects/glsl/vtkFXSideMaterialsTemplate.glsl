//VTKFX::Section Declarations
uniform vec3 @P@frontAmbient;
uniform vec3 @P@frontDiffuse;
uniform vec3 @P@frontSpecular;
uniform float @P@frontShininess;
uniform float @P@frontOpacity;
uniform float @P@frontKa;
uniform float @P@frontKd;
uniform vec3 @P@backAmbient;
uniform vec3 @P@backDiffuse;
uniform vec3 @P@backSpecular;
uniform float @P@backShininess;
uniform float @P@backOpacity;
uniform float @P@backKa;
uniform float @P@backKd;
//VTKFX::Section Material
  // two-sided: the side's material, in VTK's variables, so that effects after this one see it
  ambientColor = vtkfxFront ? @FrontAmbient@ : @BackAmbient@;
  diffuseColor = vtkfxFront ? @FrontDiffuse@ : @BackDiffuse@;
  opacity = vtkfxFront ? @FrontOpacity@ : @BackOpacity@;
//VTKFX::Section Edges
  // VTK's edge colouring, which the lines above replaced, done again
  diffuseColor = mix(diffuseColor, vec3(0.0), emix);
  ambientColor = mix(ambientColor, edgeColor, emix);
//VTKFX::Section Unlit
  gl_FragData[0] = vec4(ambientColor + diffuseColor, opacity); // two-sided, unlit
//VTKFX::Section Specular
  specularColor = vtkfxFront ? @P@frontSpecular : @P@backSpecular;
  specularPower = vtkfxFront ? @P@frontShininess : @P@backShininess;
//VTKFX::Section PerPixel
  { // two-sided lighting, per pixel: VTK's lights with the side's normal
    vec3 d = vec3(0.0), s = vec3(0.0);
@Lights@
    gl_FragData[0] = vec4(ambientColor + d * diffuseColor + s * specularColor, opacity);
  }
//VTKFX::Section PerVertex
  { // two-sided lighting, per vertex: the factors of both sides, interpolated
    vec3 d = vtkfxFront ? @P@frontDiffuseLightVSOutput : @P@backDiffuseLightVSOutput;
    vec3 s = vtkfxFront ? @P@frontSpecularLightVSOutput : @P@backSpecularLightVSOutput;
    gl_FragData[0] = vec4(ambientColor + d * diffuseColor + s * specularColor, opacity);
  }
//VTKFX::Section VertexDeclarations
uniform float @P@frontShininess;
uniform float @P@backShininess;
//VTKFX::Section Vertex
  { // two-sided lighting per vertex: both sides (vertices are bi)
    vec3 N = vtkfxHasN ? vtkfxN : vtkfxV; // no usable normal: facing the viewer
    vec3 NB = vtkfxHasN ? -vtkfxN : vtkfxV;
    vec3 fd = vec3(0.0), fs = vec3(0.0), bd = vec3(0.0), bs = vec3(0.0);
@FrontLights@
@BackLights@
    @P@frontDiffuseLightVSOutput = fd;
    @P@frontSpecularLightVSOutput = fs;
    @P@backDiffuseLightVSOutput = bd;
    @P@backSpecularLightVSOutput = bs;
  }
