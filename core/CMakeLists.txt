# libmvreid_core: every algorithm and file format. No Qt, VTK or PCL here.
# One static library per module (sources globbed from core/<module>/), so each
# module builds and tests on its own; mvreid_core gathers them all.

function(mvreid_core_module name)
  cmake_parse_arguments(M "" "" "DEPENDS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    add_library(mvreid_${name} INTERFACE)
    target_include_directories(mvreid_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    foreach(dep ${M_DEPENDS})
      target_link_libraries(mvreid_${name} INTERFACE mvreid_${dep})
    endforeach()
    target_link_libraries(mvreid_${name} INTERFACE ${M_LIBS})
    return()
  endif()
  add_library(mvreid_${name} STATIC ${sources})
  mvreid_warnings(mvreid_${name})
  mvreid_use_pch(mvreid_${name} core)
  target_include_directories(mvreid_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(dep ${M_DEPENDS})
    target_link_libraries(mvreid_${name} PUBLIC mvreid_${dep})
  endforeach()
  target_link_libraries(mvreid_${name} PUBLIC ${M_LIBS})
endfunction()

# OpenCV's imgcodecs and videoio are reached only through the plugin below: they pull in some two
# hundred shared libraries whose loading was most of the program's start-up.
set(MVREID_OPENCV opencv_core opencv_imgproc)

mvreid_core_module(util       LIBS Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads opencv_core opencv_imgproc
                              JPEG::JPEG PNG::PNG ${CMAKE_DL_LIBS})
# Every option of a run declared once (name, kind, default, range, help, settings and results keys).
mvreid_core_module(options    DEPENDS util)
mvreid_core_module(geometry   DEPENDS util LIBS ${MVREID_OPENCV})
mvreid_core_module(calibration DEPENDS geometry util LIBS ${MVREID_OPENCV} tomlplusplus::tomlplusplus)
mvreid_core_module(skeleton   DEPENDS util)
# matio is resolved with dlopen on first use (pose/matio_library.cpp): its header only.
mvreid_core_module(pose       DEPENDS skeleton options util LIBS ${MVREID_OPENCV} ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_include_directories(mvreid_pose SYSTEM PUBLIC ${MATIO_INCLUDE_DIRS})
mvreid_core_module(dataset    DEPENDS calibration geometry skeleton util LIBS ${MVREID_OPENCV})
# Detection sources other than the parts detector: the simulated detector, imported detections.
mvreid_core_module(detection  DEPENDS dataset pose skeleton options util LIBS ${MVREID_OPENCV})
# ROS bags: the import, the decoding of the messages, and the loader of the bag plugin below.
mvreid_core_module(rosbag     DEPENDS dataset calibration geometry util LIBS ${MVREID_OPENCV})
mvreid_core_module(fusion     DEPENDS geometry skeleton pose dataset detection util)
mvreid_core_module(features   DEPENDS skeleton util LIBS ${MVREID_OPENCV})
mvreid_core_module(reid       DEPENDS features skeleton dataset pose fusion util)
# Which way fused people face: evidence from faces, face keypoints and the nose (facing/).
mvreid_core_module(facing     DEPENDS fusion dataset geometry skeleton pose util LIBS ${MVREID_OPENCV})
mvreid_core_module(tracking   DEPENDS facing fusion geometry skeleton options util)
# Every measure of §4 and the evaluations of runs (pose, fusion, re-identification, PARSE).
mvreid_core_module(evaluation DEPENDS reid fusion features pose dataset detection skeleton geometry util)
mvreid_core_module(pipeline   DEPENDS pose detection fusion facing tracking reid dataset evaluation options util)
mvreid_core_module(synthetic  DEPENDS dataset geometry skeleton util LIBS ${MVREID_OPENCV})
mvreid_core_module(annotation DEPENDS dataset geometry skeleton util)
# What the studio draws over a frame-set (views and 3D scene), computed without Qt.
mvreid_core_module(overlay    DEPENDS annotation fusion pose dataset detection evaluation skeleton util)
# Calibration from the people in the scene: refining a rig (bundle adjustment) or finding it.
# Its solvers (Ceres, OpenCV's calib3d) sit behind the plugin below.
mvreid_core_module(calibration_refinement DEPENDS fusion dataset calibration geometry skeleton util)

# The plugins, each inside the module it serves (<module>/plugin/) beside its C interface:
# libmvreid_opencv_io.so: image formats other than JPEG/PNG and video, loaded by
# util/opencv_io_plugin.cpp on first use (C interface: util/opencv_io_abi.h). It is looked for
# beside the executable, in <prefix>/<libdir>/mvreid and in the build tree.
add_library(mvreid_opencv_io MODULE util/plugin/mvreid_opencv_io.cpp)
mvreid_warnings(mvreid_opencv_io)
target_include_directories(mvreid_opencv_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvreid_opencv_io PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
set_target_properties(mvreid_opencv_io PROPERTIES CXX_VISIBILITY_PRESET hidden)
install(TARGETS mvreid_opencv_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvreid)
target_compile_definitions(mvreid_util PRIVATE MVREID_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
                           MVREID_OPENCV_IO_BUILD_DIR="$<TARGET_FILE_DIR:mvreid_opencv_io>")
add_dependencies(mvreid_util mvreid_opencv_io)

# libmvreid_opencv_features.so: OpenCV's SIFT (opencv_features2d and the opencv_flann behind it)
# behind features/opencv_features_abi.h, loaded by features/sift.cpp on first use.
add_library(mvreid_opencv_features MODULE features/plugin/mvreid_opencv_features.cpp)
mvreid_warnings(mvreid_opencv_features)
target_include_directories(mvreid_opencv_features PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvreid_opencv_features PRIVATE opencv_core opencv_features2d)
set_target_properties(mvreid_opencv_features PROPERTIES CXX_VISIBILITY_PRESET hidden)
install(TARGETS mvreid_opencv_features LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvreid)
target_compile_definitions(mvreid_features PRIVATE MVREID_OPENCV_FEATURES_BUILD_DIR="$<TARGET_FILE_DIR:mvreid_opencv_features>")
add_dependencies(mvreid_features mvreid_opencv_features)

# libmvreid_opencv_faces.so: OpenCV's cascade classifiers (opencv_objdetect) behind
# facing/opencv_faces_abi.h, loaded by facing/face_detector.cpp when faces are first looked for.
add_library(mvreid_opencv_faces MODULE facing/plugin/mvreid_opencv_faces.cpp)
mvreid_warnings(mvreid_opencv_faces)
target_include_directories(mvreid_opencv_faces PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvreid_opencv_faces PRIVATE opencv_core opencv_objdetect)
set_target_properties(mvreid_opencv_faces PROPERTIES CXX_VISIBILITY_PRESET hidden)
install(TARGETS mvreid_opencv_faces LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvreid)
target_compile_definitions(mvreid_facing PRIVATE MVREID_OPENCV_FACES_BUILD_DIR="$<TARGET_FILE_DIR:mvreid_opencv_faces>")
add_dependencies(mvreid_facing mvreid_opencv_faces)

# libmvreid_rosbag_io.so: librosbag (and the roslib, Python and Boost behind it) behind the C
# interface of rosbag/rosbag_io_abi.h, loaded by rosbag/rosbag_io_plugin.cpp when a bag is
# first read; found as the OpenCV plugin is.
if(MVREID_HAVE_ROSBAG)
  add_library(mvreid_rosbag_io MODULE rosbag/plugin/mvreid_rosbag_io.cpp)
  mvreid_warnings(mvreid_rosbag_io)
  target_include_directories(mvreid_rosbag_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mvreid_rosbag_io PRIVATE mvreid_librosbag)
  set_target_properties(mvreid_rosbag_io PROPERTIES CXX_VISIBILITY_PRESET hidden)
  install(TARGETS mvreid_rosbag_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvreid)
  target_compile_definitions(mvreid_rosbag PUBLIC MVREID_HAVE_ROSBAG=1
                             PRIVATE MVREID_ROSBAG_IO_BUILD_DIR="$<TARGET_FILE_DIR:mvreid_rosbag_io>")
  add_dependencies(mvreid_rosbag mvreid_rosbag_io)
else()
  target_compile_definitions(mvreid_rosbag PRIVATE MVREID_ROSBAG_IO_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}")
endif()

# libmvreid_calibration_solvers.so: Ceres Solver (with glog, SuiteSparse, BLAS/LAPACK and the
# Fortran run-time behind it: some 25 libraries, 4-6 ms of CPU at every start) and OpenCV's
# calib3d (which the product does not link) behind calibration_refinement/calibration_solvers_abi.h,
# loaded by calibration_refinement/calibration_solvers.cpp when a calibration is first refined or found.
add_library(mvreid_calibration_solvers MODULE calibration_refinement/plugin/mvreid_calibration_solvers.cpp)
mvreid_warnings(mvreid_calibration_solvers)
target_include_directories(mvreid_calibration_solvers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvreid_calibration_solvers PRIVATE mvreid_ceres opencv_core opencv_calib3d)
set_target_properties(mvreid_calibration_solvers PROPERTIES CXX_VISIBILITY_PRESET hidden)
install(TARGETS mvreid_calibration_solvers LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvreid)
target_compile_definitions(mvreid_calibration_refinement PRIVATE
                           MVREID_CALIBRATION_SOLVERS_BUILD_DIR="$<TARGET_FILE_DIR:mvreid_calibration_solvers>")
add_dependencies(mvreid_calibration_refinement mvreid_calibration_solvers)

add_library(mvreid_core INTERFACE)
target_link_libraries(mvreid_core INTERFACE
  mvreid_util mvreid_options mvreid_geometry mvreid_calibration mvreid_skeleton mvreid_pose mvreid_dataset mvreid_detection
  mvreid_rosbag mvreid_fusion mvreid_facing mvreid_tracking mvreid_features mvreid_reid mvreid_evaluation mvreid_pipeline
  mvreid_synthetic mvreid_annotation mvreid_overlay
  mvreid_calibration_refinement)
target_compile_definitions(mvreid_util PUBLIC MVREID_VERSION="${PROJECT_VERSION}")
