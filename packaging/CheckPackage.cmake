# Builds the Debian package, unpacks it with dpkg -x into a temporary root and runs the
# installed programs from there: `mvreid --version` (which loads neither matio, librosbag nor MPI),
# OpenCV's codecs plugin, a .mat model read through matio, a bag imported through the ROS bag
# plugin, a demo dataset written by the installed CLI, and the studio's screenshot mode on it.
set(work "${BINARY_DIR}/check-package")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")

execute_process(COMMAND cpack -G DEB -B "${work}/out" --config "${BINARY_DIR}/CPackConfig.cmake"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed (${rc}):\n${out}\n${err}")
endif()
file(GLOB debs "${work}/out/*.deb")
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one .deb in ${work}/out, found ${n}: ${debs}")
endif()

execute_process(COMMAND dpkg-deb --field "${debs}" Depends OUTPUT_VARIABLE depends RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT depends MATCHES "libc6")
  message(FATAL_ERROR "package dependencies look wrong: '${depends}'")
endif()
if(GUI AND NOT depends MATCHES "libqt6widgets6")
  message(FATAL_ERROR "package does not depend on Qt6 widgets: '${depends}'")
endif()
if(depends MATCHES "libqt5")
  message(FATAL_ERROR "package depends on Qt5: '${depends}'")
endif()

set(root "${work}/root")
execute_process(COMMAND dpkg -x "${debs}" "${root}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg -x failed")
endif()

execute_process(COMMAND "${root}/usr/bin/mvreid" --version OUTPUT_VARIABLE version RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT version MATCHES "${VERSION}")
  message(FATAL_ERROR "installed mvreid --version failed (${rc}): '${version}'")
endif()

# A plugin of the project as the installed mvreid finds it, in ../<libdir>/mvreid: installed,
# every library it needs resolved, `library` among them, and the package depending on each of
# the packages matched by the regexes after it (dpkg-shlibdeps saw the plugin too).
function(check_plugin name library)
  file(GLOB plugin "${root}/usr/lib/mvreid/${name}" "${root}/usr/lib/*/mvreid/${name}")
  if(NOT plugin)
    message(FATAL_ERROR "package lacks /usr/<libdir>/mvreid/${name}")
  endif()
  execute_process(COMMAND ldd "${plugin}" OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR libs MATCHES "not found" OR NOT libs MATCHES "${library}")
    message(FATAL_ERROR "installed ${plugin} does not resolve its libraries:\n${libs}")
  endif()
  foreach(package ${ARGN})
    if(NOT depends MATCHES "${package}")
      message(FATAL_ERROR "package does not depend on ${package} (the plugin ${name}'s): '${depends}'")
    endif()
  endforeach()
endfunction()

# OpenCV's codecs and video, and its features (SIFT).
check_plugin(libmvreid_opencv_io.so libopencv_imgcodecs libopencv-imgcodecs libopencv-videoio)
check_plugin(libmvreid_opencv_features.so libopencv_features2d libopencv-features2d)
# Ceres and OpenCV's calib3d: the calibration solvers (calib refine, calib from-people).
check_plugin(libmvreid_calibration_solvers.so libceres libceres libopencv-calib3d)

# matio and librosbag are loaded only when a .mat file or a bag is read: the program links
# neither, the package still depends on both.
execute_process(COMMAND ldd "${root}/usr/bin/mvreid" OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR libs MATCHES "libmatio|librosbag|libhdf5|libmpi|libopencv_features2d")
  message(FATAL_ERROR "installed mvreid links matio, librosbag, MPI or OpenCV's features, which it should load on first use:\n${libs}")
endif()
if(MPI)
  check_plugin(libmvreid_mpi.so libmpi libopenmpi)
endif()
if(NOT depends MATCHES "libmatio11")
  message(FATAL_ERROR "package does not depend on matio (loaded with dlopen): '${depends}'")
endif()
file(MAKE_DIRECTORY "${work}/cache")
execute_process(COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${work}/cache MVREID_NO_CACHE=1
                        "${root}/usr/bin/mvreid" detect --model "${SOURCE_DIR}/tests/data/malformed/model/valid_tiny.mat"
                        --top 1 "${SOURCE_DIR}/tests/data/malformed/dataset/valid/images/a0.jpg"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^[-0-9.]+(,[-0-9.]+)+\n$")
  message(FATAL_ERROR "installed mvreid detect on a .mat model failed (${rc}): '${out}' ${err}")
endif()
if(ROSBAG)
  check_plugin(libmvreid_rosbag_io.so librosbag librosbag)
  execute_process(COMMAND "${root}/usr/bin/mvreid" import rosbag "${SOURCE_DIR}/tests/data/malformed/rosbag/valid.bag"
                          --output "${work}/bag" --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${work}/bag/dataset.json" OR NOT EXISTS "${work}/bag/images/cam2/000003.jpg")
    message(FATAL_ERROR "installed mvreid import rosbag failed (${rc}): ${err}")
  endif()
endif()

if(GUI)
  foreach(f share/applications/mvreid-studio.desktop share/metainfo/io.github.mvreid.studio.metainfo.xml
            share/icons/hicolor/scalable/apps/mvreid-studio.svg)
    if(NOT EXISTS "${root}/usr/${f}")
      message(FATAL_ERROR "package lacks /usr/${f}")
    endif()
  endforeach()
  execute_process(COMMAND "${root}/usr/bin/mvreid" demo --output "${work}/demo" --framesets 2 --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed mvreid demo failed: ${err}")
  endif()
  execute_process(COMMAND "${root}/usr/bin/mvreid-studio" --dataset "${work}/demo" --frameset 1
                          --screenshot "${work}/studio.png"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${work}/studio.png")
    message(FATAL_ERROR "installed mvreid-studio --screenshot failed (${rc}): ${err}")
  endif()
  file(SIZE "${work}/studio.png" size)
  if(size LESS 10000)
    message(FATAL_ERROR "studio screenshot is suspiciously small (${size} bytes)")
  endif()
endif()
message(STATUS "package ${debs} installs and runs")
