# PointGI: real-time global illumination on point clouds for ParaView and VTK.
# Finds ParaView's SDK, scans ./paraview.plugin, builds the plugin (Plugin/,
# which pulls in the Rendering module), the CLI renderer and the tests.
cmake_minimum_required(VERSION 3.16)
project(PointGI VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif ()

find_package(ParaView 5.11 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR REQUIRED)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

set(POINTGI_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Shaders")

# Planted faults for the mutation tests (Rendering/vtkPointGIFaults.h): with this
# option the environment variable POINTGI_FAULT=name plants a named fault; without
# the variable nothing changes. The `mutation` tests (Testing/Mutation) need it.
option(POINTGI_FAULT_INJECTION "Let POINTGI_FAULT plant faults for the mutation tests" ON)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
# paraview_plugin_build() adds the directory of each plugin's description file;
# the description lives at the top level (./paraview.plugin) while the plugin's
# CMake code lives in Plugin/, so point the build there.
set_property(GLOBAL PROPERTY _paraview_plugin_PointGI_file
  "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin")

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS ${plugins})

add_subdirectory(CLI)

include(CTest)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
