# Stress suite (issue 6): numerical stability and robustness. ctest label
# `stress`; every case is small (<= 100k points, small images) and fast.
#   ctest -L stress --output-on-failure
set(stress_tests
  TestPointGIStressGeoreferenced
  TestPointGIStressBadData
  TestPointGIStressSingularities
  TestPointGIStressExtremeSettings
  TestPointGIStressLifetime
  TestPointGIStressMissingCapability
  TestPointGIStressWriteData
  TestPointGIStressCheckPNG)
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
  VTK::IOImage
  VTK::IOLegacy
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::InteractionStyle
  VTK::glew
  VTK::opengl)
vtk_module_autoinit(
  TARGETS PointGIStressTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

function (pointgi_stress_test name)
  add_test(NAME PointGI.Stress.${name} COMMAND PointGIStressTests ${ARGN})
  set_tests_properties(PointGI.Stress.${name} PROPERTIES LABELS "stress" TIMEOUT 120)
endfunction ()

pointgi_stress_test(GeoreferencedTranslation TestPointGIStressGeoreferenced --mode translate)
pointgi_stress_test(Scale TestPointGIStressGeoreferenced --mode scale)
# The same with the light G-buffer's visibility path (automatic only for dense clouds).
pointgi_stress_test(Scale-lightvis TestPointGIStressGeoreferenced --mode scale)
set_tests_properties(PointGI.Stress.Scale-lightvis PROPERTIES ENVIRONMENT "POINTGI_LIGHT_GBUFFER=visibility")
pointgi_stress_test(GeoreferencedTranslation-lightvis TestPointGIStressGeoreferenced --mode translate)
set_tests_properties(PointGI.Stress.GeoreferencedTranslation-lightvis PROPERTIES ENVIRONMENT "POINTGI_LIGHT_GBUFFER=visibility")
pointgi_stress_test(BadData TestPointGIStressBadData)
pointgi_stress_test(Singularities TestPointGIStressSingularities)
pointgi_stress_test(ExtremeSettings TestPointGIStressExtremeSettings)
# Two 4096 x 4096 frames and an 8192 x 8192 ISM atlas: about 35 s on an idle llvmpipe.
set_tests_properties(PointGI.Stress.ExtremeSettings PROPERTIES TIMEOUT 300)
pointgi_stress_test(Lifetime TestPointGIStressLifetime)
pointgi_stress_test(MissingCapability TestPointGIStressMissingCapability)

# Command-line cases: bad flags are refused, broken files render (or fail)
# with one clear message, a 1 x 1 image works.
set(cli $<TARGET_FILE:pointgi-render>)
set(sdata "${POINTGI_TEST_TEMP_DIR}/stress")
add_test(NAME PointGI.Stress.CLI.WriteData
  COMMAND ${CMAKE_COMMAND} -E make_directory "${sdata}")
add_test(NAME PointGI.Stress.CLI.WriteDataFiles COMMAND PointGIStressTests TestPointGIStressWriteData "${sdata}")
set_tests_properties(PointGI.Stress.CLI.WriteData PROPERTIES LABELS "stress" FIXTURES_SETUP stress_dir)
set_tests_properties(PointGI.Stress.CLI.WriteDataFiles PROPERTIES LABELS "stress"
  FIXTURES_REQUIRED stress_dir FIXTURES_SETUP stress_data)
function (pointgi_stress_cli name rc regex count_regex count_max)
  add_test(NAME PointGI.Stress.CLI.${name}
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=${ARGN}" "-DEXPECT_RC=${rc}" "-DEXPECT_REGEX=${regex}"
      "-DCOUNT_REGEX=${count_regex}" "-DCOUNT_MAX=${count_max}"
      -P "${PROJECT_SOURCE_DIR}/Testing/CLI/check_cli.cmake")
  set_tests_properties(PointGI.Stress.CLI.${name} PROPERTIES LABELS "stress"
    FIXTURES_REQUIRED stress_data TIMEOUT 120)
endfunction ()
set(small --width 64 --height 48 --vpls 32 --ism-resolution 16 --shadow-map-resolution 256)
pointgi_stress_cli(NegativeIntensity 2 "--light-intensity must be in" "must be in" 1
  ${cli} --light-intensity -1)
pointgi_stress_cli(NaNIntensity 2 "--light-intensity needs a number" "needs a number" 1
  ${cli} --light-intensity nan)
pointgi_stress_cli(InfIntensity 2 "--light-intensity needs a number" "needs a number" 1
  ${cli} --light-intensity inf)
pointgi_stress_cli(NaNLightPosition 2 "--light-position needs three numbers" "needs three" 1
  ${cli} --light-position nan,1,0)
# The sun and the sky: bad values refused with a message; bad data rendered with its messages only.
pointgi_stress_cli(NegativeSunIrradiance 2 "--sun-irradiance must be in" "must be in" 1
  ${cli} --sun-irradiance -1)
pointgi_stress_cli(InfSkyIrradiance 2 "--sky-irradiance needs a number" "needs a number" 1
  ${cli} --sky-irradiance inf)
pointgi_stress_cli(NaNSunDirection 2 "--sun-direction needs three numbers" "needs three" 1
  ${cli} --sun-direction nan,1,0)
pointgi_stress_cli(NegativeSkyColor 2 "--sky-color: SkyColor needs non-negative components" "non-negative" 1
  ${cli} --sky-color 1,-1,1)
pointgi_stress_cli(SunSkyNaNPoints 0 "dropped [0-9]+ point\\(s\\) with NaN or Inf" "ERR" 0
  ${cli} "${sdata}/nan.vtk" ${small} --lights sun,sky --sky-samples 8 --hdr "${sdata}/nan_sun.exr")
pointgi_stress_cli(SunSkyNoNormals 0 "has no normals: estimated normals" "ERR" 0
  ${cli} "${sdata}/nonormals.vtk" ${small} --lights sun,sky --sky-samples 8)
pointgi_stress_cli(SunSkyBelowHorizon 0 "below the horizon" "ERR" 0
  ${cli} --points 2000 ${small} --sun-date 2025-12-21T12:00+01:00 --latitude 69.6 --longitude 19)
pointgi_stress_cli(Image1x1 0 "1x1" "WARN|ERR" 0
  ${cli} --points 2000 --width 1 --height 1 --hdr "${sdata}/1x1.exr")
pointgi_stress_cli(NaNPoints 0 "dropped [0-9]+ point\\(s\\) with NaN or Inf" "dropped [0-9]+ point" 1
  ${cli} "${sdata}/nan.vtk" ${small} --hdr "${sdata}/nan.exr" --out "${sdata}/nan.png")
# The camera and light placed from the finite points: not a black image (before
# the fix: NaN/Inf bounds, 0 lit pixels). The camera and the automatic spot are
# outside the closed room, so what is lit is the rim and light through the
# sparse cloud's gaps: 393 lit pixels with whole disks, 40 with splats clipped
# at edges (the default: no overhang past the walls' rims to catch the light).
add_test(NAME PointGI.Stress.CLI.NaNPointsNotBlack
  COMMAND PointGIStressTests TestPointGIStressCheckPNG "${sdata}/nan.png" 20)
# nan.png comes from PointGI.Stress.CLI.NaNPoints, which deletes it (and nan.exr)
# before it runs (check_cli.cmake deletes every --out/--hdr/--timings output
# first): a png left by an earlier run cannot pass. Through the fixture, this
# check is not run (and counts as failed) when NaNPoints fails.
set_tests_properties(PointGI.Stress.CLI.NaNPoints PROPERTIES FIXTURES_SETUP stress_nan_png)
set_tests_properties(PointGI.Stress.CLI.NaNPointsNotBlack PROPERTIES LABELS "stress"
  FIXTURES_REQUIRED "stress_data;stress_nan_png")
# Points without normals: the CLI estimates them (as the ParaView representation does), once.
pointgi_stress_cli(NoNormals 0 "has no normals: estimated normals" "estimated normals" 1
  ${cli} "${sdata}/nonormals.vtk" ${small} --hdr "${sdata}/nonormals.exr")
pointgi_stress_cli(Triangles 0 "median frame" "WARN|ERR" 0
  ${cli} "${sdata}/triangles.vtk" ${small} --hdr "${sdata}/triangles.exr")
pointgi_stress_cli(NoCells 0 "median frame" "WARN|ERR" 0
  ${cli} "${sdata}/nocells.vtk" ${small} --hdr "${sdata}/nocells.exr")
