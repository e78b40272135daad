# PointGI::Filters (issue 7): vtkPointGILASReader, vtkPointGINormalEstimation,
# vtkPointGIAttributeAlbedo, and their ServerManager XML (PointGIFilters.xml).
set(classes
  vtkPointGIAttributeAlbedo
  vtkPointGILASReader
  vtkPointGINormalEstimation)

vtk_module_add_module(PointGI::Filters
  CLASSES ${classes})
paraview_add_server_manager_xmls(
  XMLS PointGIFilters.xml)

# LAS/LAZ decoding runs laspy in the project's venv (Tools/setup.d/60-lidar.sh),
# found at run time through these build-time defaults; POINTGI_PYTHON and
# POINTGI_LAS2VTK in the environment override them.
set(POINTGI_LIDAR_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
  "Python with laspy + lazrs used by the PointGI LAS/LAZ reader")
vtk_module_definitions(PointGI::Filters PRIVATE
  "POINTGI_LIDAR_PYTHON=\"${POINTGI_LIDAR_PYTHON}\""
  "POINTGI_LAS2VTK_SCRIPT=\"${CMAKE_CURRENT_SOURCE_DIR}/pointgi_las2vtk.py\"")

# PCL: Debian's runtime libraries + libpcl-dev's headers unpacked into
# .deps/pcl by Tools/setup.d/60-lidar.sh (libpcl-dev itself conflicts with
# python3-paraview, TOOLCHAIN.md pitfall 1). Without them the filter uses VTK's
# vtkPCANormalEstimation only.
set(POINTGI_PCL_PREFIX "${PROJECT_SOURCE_DIR}/.deps/pcl" CACHE PATH
  "Prefix holding usr/include/pcl-1.13 (libpcl-dev's headers)")
find_path(POINTGI_PCL_INCLUDE_DIR pcl/features/normal_3d_omp.h
  HINTS "${POINTGI_PCL_PREFIX}/usr/include/pcl-1.13" /usr/include/pcl-1.13 NO_DEFAULT_PATH)
find_path(POINTGI_EIGEN_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3)
set(_pcl_libs)
foreach (_lib IN ITEMS features search kdtree common)
  find_library(POINTGI_PCL_${_lib}_LIBRARY
    NAMES pcl_${_lib} libpcl_${_lib}.so.1.13 PATHS /usr/lib/x86_64-linux-gnu)
  list(APPEND _pcl_libs "${POINTGI_PCL_${_lib}_LIBRARY}")
endforeach ()
find_library(POINTGI_LZ4_LIBRARY NAMES lz4)
find_package(OpenMP COMPONENTS CXX)
if (POINTGI_PCL_INCLUDE_DIR AND POINTGI_EIGEN_INCLUDE_DIR AND POINTGI_PCL_features_LIBRARY
    AND POINTGI_PCL_search_LIBRARY AND POINTGI_PCL_kdtree_LIBRARY AND POINTGI_PCL_common_LIBRARY
    AND OpenMP_CXX_FOUND)
  message(STATUS "PointGI: PCL normal estimation with ${POINTGI_PCL_INCLUDE_DIR}")
  vtk_module_include(PointGI::Filters PRIVATE
    "${POINTGI_PCL_INCLUDE_DIR}" "${POINTGI_EIGEN_INCLUDE_DIR}")
  vtk_module_link(PointGI::Filters PRIVATE ${_pcl_libs} ${POINTGI_LZ4_LIBRARY} OpenMP::OpenMP_CXX)
  vtk_module_definitions(PointGI::Filters PRIVATE POINTGI_HAVE_PCL=1)
else ()
  message(WARNING "PointGI: PCL headers/libraries not found (run ./pointgi setup); "
    "normal estimation uses VTK's vtkPCANormalEstimation only")
endif ()
