# Stress suite (issue 6): numerical stability and robustness. ctest label
# `stress`; every case is small (<= 100k points, small images) and fast.
#   ctest -L stress --output-on-failure
set(stress_tests
  TestPointGIStressGeoreferenced
  TestPointGIStressBadData
  TestPointGIStressSingularities)
set(stress_sources)
foreach (t IN LISTS stress_tests)
  list(APPEND stress_sources "${t}.cxx")
endforeach ()
create_test_sourcelist(stress_driver PointGIStressTests.cxx ${stress_sources})
add_executable(PointGIStressTests ${stress_driver})
target_include_directories(PointGIStressTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PointGIStressTests PRIVATE
  PointGI::Rendering
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersSources
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::InteractionStyle
  VTK::glew)
vtk_module_autoinit(
  TARGETS PointGIStressTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

function (pointgi_stress_test name)
  add_test(NAME PointGI.Stress.${name} COMMAND PointGIStressTests ${ARGN})
  set_tests_properties(PointGI.Stress.${name} PROPERTIES LABELS "stress" TIMEOUT 120)
endfunction ()

pointgi_stress_test(GeoreferencedTranslation TestPointGIStressGeoreferenced --mode translate)
pointgi_stress_test(Scale TestPointGIStressGeoreferenced --mode scale)
pointgi_stress_test(BadData TestPointGIStressBadData)
pointgi_stress_test(Singularities TestPointGIStressSingularities)
