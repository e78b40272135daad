set(classes
  vtkPointGIAccumulatePass
  vtkPointGICameraGBufferPass
  vtkPointGIComposePass
  vtkPointGIDepthComposite
  vtkPointGIDirectLightingPass
  vtkPointGIFilterPass
  vtkPointGIFrameGraph
  vtkPointGIFrameResources
  vtkPointGIIndirectCachePass
  vtkPointGIIndirectShadingPass
  vtkPointGIISMPass
  vtkPointGILightGBufferPass
  vtkPointGIPass
  vtkPointGIPointBuffer
  vtkPointGIPreset
  vtkPointGIPullPushPass
  vtkPointGIRedistributionPass
  vtkPointGISceneSource
  vtkPointGISkyPass
  vtkPointGIStagePass
  vtkPointGIVPLSeedingPass)

# Not wrapped (it includes GLM): C++ only.
set(private_headers
  vtkPointGIFaults.h
  vtkPointGILightRecord.h
  vtkPointGISettings.h
  vtkPointGISolarPosition.h
  vtkPointGISkyModel.h
  vtkPointGIGeoLocation.h
  vtkPointGISceneAnalysis.h
  vtkPointGIView.h
  vtkPointGILevelOfDetail.h
  vtkPointGIFormulas.h
  vtkPointGIStageState.h)

# Every stage's GLSL lives in Shaders/; each file is embedded as a C string
# named after the file (Shaders/pointgi_direct_fs.glsl -> pointgi_direct_fs).
set(shader_files
  pointgi_formulas.glsl
  pointgi_point_buffer.glsl
  pointgi_splat_vs.glsl
  pointgi_gbuffer_fs.glsl
  pointgi_gbuffer_outputs.glsl
  pointgi_fullscreen_vs.glsl
  pointgi_direct_fs.glsl
  pointgi_compose_fs.glsl
  pointgi_vpl_seed_fs.glsl
  pointgi_ism_vs.glsl
  pointgi_ism_fs.glsl
  pointgi_ism_splat.glsl
  pointgi_ism_cs.glsl
  pointgi_pullpush_fs.glsl
  pointgi_indirect_fs.glsl
  pointgi_vpl_pack_fs.glsl
  pointgi_filter_fs.glsl
  pointgi_indirect_cache.glsl
  pointgi_indirect_cache_mask_fs.glsl
  pointgi_indirect_cache_spread_cs.glsl
  pointgi_indirect_cache_display_fs.glsl
  pointgi_visibility.glsl
  pointgi_light.glsl
  pointgi_splat_size.glsl
  pointgi_splat_clip.glsl
  pointgi_visbuf_fs.glsl
  pointgi_visbuf_resolve_fs.glsl
  pointgi_vpl_outputs.glsl
  pointgi_redistribute.glsl
  pointgi_redistribute_vs.glsl
  pointgi_redistribute_fs.glsl
  pointgi_redistribute_finalize_fs.glsl
  pointgi_sky_cs.glsl
  pointgi_exposure_cs.glsl
  pointgi_accumulate_fs.glsl)

set(sources)
foreach (shader IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${POINTGI_SHADER_DIR}/${shader}"
    EXPORT_SYMBOL "POINTGIRENDERING_NO_EXPORT"
    EXPORT_HEADER "PointGIRenderingModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND sources "${source}")
  list(APPEND private_headers "${header}")
endforeach ()

vtk_module_add_module(PointGI::Rendering
  CLASSES ${classes}
  SOURCES ${sources} vtkPointGILightRecord.cxx vtkPointGISettings.cxx vtkPointGISolarPosition.cxx
    vtkPointGISkyModel.cxx vtkPointGIGeoLocation.cxx vtkPointGISceneAnalysis.cxx
    vtkPointGIView.cxx vtkPointGILevelOfDetail.cxx
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(PointGI::Rendering PUBLIC
  "$<BUILD_INTERFACE:${POINTGI_SHADER_DIR}>")
vtk_module_link(PointGI::Rendering PUBLIC glm::glm)
# The sun's position for a date and place (vtkPointGISolarPosition): libnova (Debian libnova-dev).
find_path(POINTGI_LIBNOVA_INCLUDE_DIR libnova/libnova.h REQUIRED)
find_library(POINTGI_LIBNOVA_LIBRARY nova REQUIRED)
vtk_module_include(PointGI::Rendering PRIVATE "${POINTGI_LIBNOVA_INCLUDE_DIR}")
vtk_module_link(PointGI::Rendering PRIVATE "${POINTGI_LIBNOVA_LIBRARY}")
# Latitude and longitude from the data's CRS (vtkPointGIGeoLocation): PROJ (Debian libproj-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(POINTGI_PROJ REQUIRED IMPORTED_TARGET proj)
vtk_module_link(PointGI::Rendering PRIVATE PkgConfig::POINTGI_PROJ)
vtk_module_definitions(PointGI::Rendering PRIVATE
  GLM_FORCE_CXX17)
if (POINTGI_FAULT_INJECTION)
  # PUBLIC: the tests' CPU view of the formulas (vtkPointGIFormulas.h) sees the faults too.
  vtk_module_definitions(PointGI::Rendering PUBLIC POINTGI_FAULT_INJECTION)
endif ()
