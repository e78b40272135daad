# PointGI tests. The whole suite runs under `./pointgi test` (ctest under Xvfb).
# Labels: rendering (C++ regression/analytic tests), cli, paraview (pvpython).
set(POINTGI_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(POINTGI_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(POINTGI_TEST_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${POINTGI_TEST_TEMP_DIR}")

add_subdirectory(Image)
add_subdirectory(Cxx)
add_subdirectory(CLI)
add_subdirectory(Stress)
add_subdirectory(Accuracy)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Python/CMakeLists.txt")
  add_subdirectory(Python)
endif ()
add_subdirectory(LiDAR)
add_subdirectory(Mutation)
add_subdirectory(Docs)
