# VTK-style C++ tests: int TestXxx(int argc, char* argv[]) in TestXxx.cxx, one
# driver executable; image tests compare the window with Data/Baseline/TestXxx.png
# through PointGIRegressionTestImage (Testing/Image: means, tile means and
# relative RMSE, strict enough to see a 10% change). The test image is written
# to build/Testing/Temporary/.
set(image_tests
  TestPointGICornellDirect
  TestPointGIComposite)
set(plain_tests
  TestPointGIAnalyticPlane
  TestPointGISunPlane
  TestPointGISunSoftShadow
  TestPointGISky
  TestPointGILightLinearity
  TestPointGIPointLight
  TestPointGIFollowLights
  TestPointGIFormulas
  TestPointGIFrameGraph
  TestPointGISceneAnalysis
  TestPointGISphereFurnace
  TestPointGIFurnaceBounces
  TestPointGICornellBounces
  TestPointGILightCache
  TestPointGIPartialLight
  TestPointGICacheSweep
  TestPointGITwoSided
  TestPointGIIndirectCache
  TestPointGISkips
  TestPointGIGlossyHighlight
  TestPointGISplatSprites
  TestPointGIEdgeClip
  TestPointGIAutomaticLight
  TestPointGIVPLReference
  TestPointGIISMUnits
  TestPointGIVPLSeeding
  TestPointGIIndirectShadow
  TestPointGIProgressive)
set(extra_sources
  TestPointGICornellGI)

set(all_tests ${image_tests} ${plain_tests} ${extra_sources})
set(test_sources)
foreach (t IN LISTS all_tests)
  list(APPEND test_sources "${t}.cxx")
endforeach ()
create_test_sourcelist(driver_sources PointGICxxTests.cxx ${test_sources})
add_executable(PointGICxxTests ${driver_sources})
target_link_libraries(PointGICxxTests PRIVATE
  PointGI::Rendering
  PointGITestImage
  VTK::CommonCore
  VTK::FiltersSources
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::RenderingUI
  VTK::InteractionStyle
  VTK::TestingRendering
  VTK::glew)
vtk_module_autoinit(
  TARGETS PointGICxxTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingUI)

foreach (t IN LISTS image_tests)
  add_test(NAME PointGI.${t}
    COMMAND PointGICxxTests ${t}
      -T "${POINTGI_TEST_TEMP_DIR}"
      -V "${POINTGI_BASELINE_DIR}/${t}.png")
  set_tests_properties(PointGI.${t} PROPERTIES LABELS "rendering")
endforeach ()
foreach (s IN ITEMS 1 4)
  add_test(NAME PointGI.TestPointGICornellGI-interleave${s}
    COMMAND PointGICxxTests TestPointGICornellGI --interleave ${s}
      -T "${POINTGI_TEST_TEMP_DIR}"
      -V "${POINTGI_BASELINE_DIR}/TestPointGICornellGI-interleave${s}.png")
  set_tests_properties(PointGI.TestPointGICornellGI-interleave${s} PROPERTIES LABELS "rendering")
endforeach ()
# The compute-shader ISM path (chosen automatically only for large clouds) on the ISM tests.
foreach (t IN ITEMS TestPointGIISMUnits TestPointGIIndirectShadow TestPointGISphereFurnace TestPointGIPartialLight)
  add_test(NAME PointGI.${t}-compute COMMAND PointGICxxTests ${t} -T "${POINTGI_TEST_TEMP_DIR}")
  set_tests_properties(PointGI.${t}-compute PROPERTIES LABELS "rendering"
    ENVIRONMENT "POINTGI_ISM_SPLATTING=compute")
endforeach ()
# The light G-buffer's visibility path (chosen automatically only from 0.15
# points per shadow-map texel, more than these tests draw) on the tests that
# read the shadow map and the importance.
foreach (t IN ITEMS TestPointGIAnalyticPlane TestPointGISunPlane TestPointGIVPLSeeding TestPointGIFurnaceBounces TestPointGIIndirectShadow)
  add_test(NAME PointGI.${t}-lightvis COMMAND PointGICxxTests ${t} -T "${POINTGI_TEST_TEMP_DIR}")
  set_tests_properties(PointGI.${t}-lightvis PROPERTIES LABELS "rendering"
    ENVIRONMENT "POINTGI_LIGHT_GBUFFER=visibility")
endforeach ()
add_test(NAME PointGI.TestPointGICornellDirect-lightvis
  COMMAND PointGICxxTests TestPointGICornellDirect -T "${POINTGI_TEST_TEMP_DIR}"
    -V "${POINTGI_BASELINE_DIR}/TestPointGICornellDirect.png")
set_tests_properties(PointGI.TestPointGICornellDirect-lightvis PROPERTIES LABELS "rendering"
  ENVIRONMENT "POINTGI_LIGHT_GBUFFER=visibility")
# The light-side stages on a stratified quarter of the furnace's points.
add_test(NAME PointGI.TestPointGIFurnaceBounces-subset
  COMMAND PointGICxxTests TestPointGIFurnaceBounces --light-side-budget 25000 -T "${POINTGI_TEST_TEMP_DIR}")
set_tests_properties(PointGI.TestPointGIFurnaceBounces-subset PROPERTIES LABELS "rendering")
foreach (k IN ITEMS 2 3 4)
  add_test(NAME PointGI.TestPointGICornellGI-bounces${k}
    COMMAND PointGICxxTests TestPointGICornellGI --bounces ${k}
      -T "${POINTGI_TEST_TEMP_DIR}"
      -V "${POINTGI_BASELINE_DIR}/TestPointGICornellGI-bounces${k}.png")
  set_tests_properties(PointGI.TestPointGICornellGI-bounces${k} PROPERTIES LABELS "rendering")
endforeach ()
foreach (t IN LISTS plain_tests)
  add_test(NAME PointGI.${t} COMMAND PointGICxxTests ${t} -T "${POINTGI_TEST_TEMP_DIR}")
  set_tests_properties(PointGI.${t} PROPERTIES LABELS "rendering")
endforeach ()
