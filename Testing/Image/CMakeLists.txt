# PointGI's image comparison (PointGIImageCompare.h): a library for the C++
# tests and the pointgi-image-compare tool for the pvpython tests, the LiDAR
# render check and the mutation tests.
add_library(PointGITestImage STATIC
  PointGIImageCompare.cxx
  PointGIRegressionTest.cxx)
target_include_directories(PointGITestImage PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PointGITestImage PUBLIC
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOImage
  VTK::RenderingCore
  OpenEXR::OpenEXR)

add_executable(pointgi-image-compare pointgi_image_compare.cxx)
target_link_libraries(pointgi-image-compare PRIVATE PointGITestImage)
