set(classes
  vtkFXAlphaCutoutEffect
  vtkFXAttenuationMapEffect
  vtkFXBlendingPass
  vtkFXBodyThicknessPass
  vtkFXBrushedMetalEffect
  vtkFXCookieEffect
  vtkFXCutawayEffect
  vtkFXEffect
  vtkFXEffectStack
  vtkFXFloatCapturePass
  vtkFXFrameReport
  vtkFXFresnelEffect
  vtkFXGlossyTextureEffect
  vtkFXImageReader
  vtkFXLightModel
  vtkFXLightTextureEffect
  vtkFXNormalMapEffect
  vtkFXOrderIndependentPass
  vtkFXParallaxEffect
  vtkFXOutlinePass
  vtkFXPerPixelListPass
  vtkFXPerPixelListStatistics
  vtkFXPlanarShadowPass
  vtkFXPolyDataMapper
  vtkFXProjectorPass
  vtkFXShaderCode
  vtkFXShaderDebugEffect
  vtkFXSideMaterials
  vtkFXSilhouetteEffect
  vtkFXSkylightEffect
  vtkFXSphereCaster
  vtkFXSphereShadowEffect
  vtkFXSphereImpostorMapper
  vtkFXSphericalTextureEffect
  vtkFXTextureEffect
  vtkFXTextureLayersEffect
  vtkFXToonEffect
  vtkFXTranslucentBodyEffect
  vtkFXTranslucentPass
  vtkFXTranslucentSurfaceEffect
  vtkFXTwoSidedLightingEffect
  vtkFXUniforms
  vtkFXWeightedBlendPass)

# GLSL lives in glsl/*.glsl and is embedded as C strings at build time, the way
# VTK embeds its own templates.
file(GLOB vtkfx_glsl_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl")
set(glsl_sources)
set(glsl_headers)
foreach(glsl IN LISTS vtkfx_glsl_files)
  vtk_encode_string(
    INPUT         "${glsl}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND glsl_sources "${source}")
  list(APPEND glsl_headers "${header}")
endforeach()

vtk_module_add_module(vtkfx::Effects
  CLASSES ${classes}
  SOURCES vtkFXDrawScale.cxx vtkFXEffectTexture.cxx vtkFXMeshTurns.cxx vtkFXRenderTarget.cxx vtkFXShaderComposer.cxx vtkFXTranslucentTargets.cxx vtkfxDescriptions.cxx
    ${glsl_sources}
  HEADERS vtkfxDescriptions.h
  PRIVATE_HEADERS vtkfxOpenGL.h vtkFXDrawScale.h vtkFXEffectTexture.h vtkFXMeshTurns.h vtkFXRenderTarget.h vtkFXShaderComposer.h vtkFXTranslucentTargets.h ${glsl_headers})
# The image files the texture effects take (vtkFXImageReader): PNG, JPEG, OpenEXR, TIFF
vtk_module_link(vtkfx::Effects PRIVATE vtkfx::OpenImageIO)
# Nothing here knows OSMesa: the effects draw in whatever context the window
# made current (X, Qt, or vtkfx::Headless's OSMesa window).
