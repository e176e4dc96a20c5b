# Dependency discovery, Debian 12 packages only.
# Traps of this distribution (see DESIGN.md):
#  - libvtkGUISupportQt and libopencv_highgui link Qt5: never ask for them.
#  - find_package(PCL) pulls in VTK::GUISupportQt: PCL libraries are linked directly.
#  - VTK::mpi needs MPI::MPI_C: language C is enabled at the top level.

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d videoio objdetect)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)  # aniposelib TOML calibrations
# Bundle adjustment (calib refine, calib from-people), linked only by the calibration solvers
# plugin (core/calibration_refinement/plugin). Debian's CeresConfig imports the static libceres.a;
# mvreid_ceres is the shared library of the same package (libceres3) with Ceres' own headers and
# dependencies' targets, so that the plugin loads libceres.so.3 and the package depends on it.
find_package(Ceres 2.1 REQUIRED)
find_library(MVREID_CERES_SHARED NAMES libceres.so.3 libceres.so REQUIRED)
add_library(mvreid_ceres INTERFACE)
target_include_directories(mvreid_ceres SYSTEM INTERFACE $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mvreid_ceres INTERFACE ${MVREID_CERES_SHARED} glog::glog Eigen3::Eigen Threads::Threads)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(ZLIB REQUIRED)  # checking .mat structure before matio allocates for it
# JPEG and PNG are decoded directly (not through OpenCV) so that a corrupt or truncated file is
# an error instead of a warning on stderr, and the declared size is checked before allocation.
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)

# MPI is optional: with it `mpirun -np N mvreid fuse|detect` shares the work among the ranks
# (app/cli/mpi_work_sharing); without it mvreid is one process, as under mpirun it would be N.
find_package(MPI COMPONENTS C QUIET)
option(MVREID_MPI "Share fuse and detect among the ranks of an MPI job (Debian: libopenmpi-dev, openmpi-bin)"
       ${MPI_C_FOUND})
if(MVREID_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "MVREID_MPI is on but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()

if(MVREID_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(MVREID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# ROS bag import is optional: Debian's librosbag works without a ROS installation.
find_library(MVREID_ROSBAG_LIB rosbag)
find_path(MVREID_ROSBAG_INCLUDE rosbag/bag.h)
set(MVREID_HAVE_ROSBAG OFF)
if(MVREID_ROSBAG_LIB AND MVREID_ROSBAG_INCLUDE)
  set(MVREID_HAVE_ROSBAG ON)
  add_library(mvreid_librosbag INTERFACE)
  target_include_directories(mvreid_librosbag SYSTEM INTERFACE
    /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils
    /usr/include/rcutils /usr/include/ament_index_cpp)
  target_link_libraries(mvreid_librosbag INTERFACE rosbag rosbag_storage roscpp_serialization
    rostime cpp_common console_bridge boost_filesystem)
endif()

if(MVREID_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Svg Concurrent Test LinguistTools)
  # Only non-Qt VTK modules.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor CommonTransforms FiltersCore FiltersSources FiltersGeneral
    RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType RenderingLOD
    InteractionStyle InteractionWidgets IOImage ImagingCore)
  find_package(Boost REQUIRED COMPONENTS system filesystem)

  # PCL linked directly, never through find_package(PCL).
  find_path(MVREID_PCL_INCLUDE pcl/visualization/pcl_visualizer.h PATH_SUFFIXES pcl-1.13 REQUIRED)
  add_library(mvreid_pcl INTERFACE)
  target_include_directories(mvreid_pcl SYSTEM INTERFACE ${MVREID_PCL_INCLUDE})
  foreach(lib pcl_common pcl_visualization pcl_io pcl_kdtree pcl_search)
    find_library(MVREID_${lib}_LIB ${lib} REQUIRED)
    target_link_libraries(mvreid_pcl INTERFACE ${MVREID_${lib}_LIB})
  endforeach()
  target_link_libraries(mvreid_pcl INTERFACE ${VTK_LIBRARIES} Eigen3::Eigen Boost::system Boost::filesystem)
endif()
