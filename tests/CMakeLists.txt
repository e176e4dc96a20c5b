# One GoogleTest binary per core module: tests/<module>/*.cpp -> test_<module>.
# Widget tests (Qt Test) live in tests/widgets, one binary per file.
# Benchmarks: tests/bench/bench_*.cpp, one Google Benchmark binary each.

add_library(mvreid_test_support STATIC support/test_support.cpp support/pbd_reference.cpp)
target_include_directories(mvreid_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mvreid_use_pch(mvreid_test_support tests)
target_link_libraries(mvreid_test_support PUBLIC mvreid_util mvreid_pose GTest::gtest opencv_core opencv_imgcodecs opencv_videoio)
target_compile_definitions(mvreid_test_support PUBLIC
  MVREID_DEFAULT_SHARED="${MVREID_SHARED_DIR}"
  MVREID_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MVREID_BINARY_DIR="${CMAKE_BINARY_DIR}"
  MVREID_CLI_PATH="$<TARGET_FILE:mvreid>")

set(MVREID_TEST_MODULES util options geometry calibration skeleton pose dataset detection rosbag synthetic fusion facing tracking features reid evaluation pipeline annotation overlay calibration_refinement app)
foreach(module ${MVREID_TEST_MODULES})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT test_sources)
    continue()
  endif()
  add_executable(test_${module} ${test_sources})
  mvreid_warnings(test_${module})
  mvreid_use_pch(test_${module} tests)
  target_link_libraries(test_${module} PRIVATE mvreid_core mvreid_test_support GTest::gtest_main GTest::gmock)
  if(module STREQUAL "app")
    add_dependencies(test_app mvreid)
    target_link_libraries(test_app PRIVATE mvreid_cli)  # the command line in the test's process
  endif()
  # Tests that write .mat files call matio themselves; the product resolves it at run time.
  if(module MATCHES "^(pose|calibration|app)$")
    target_link_libraries(test_${module} PRIVATE PkgConfig::MATIO)
  endif()
  # The geometry and calibration tests compare against OpenCV's calib3d, which the product does
  # not use (linked without --as-needed, it would pull in features2d and flann).
  if(module MATCHES "^(geometry|calibration|calibration_refinement)$")
    target_link_libraries(test_${module} PRIVATE opencv_calib3d)
  endif()
  # The face tests compare against OpenCV's own cascade classifiers; the product reaches them
  # through its plugin.
  if(module STREQUAL "facing")
    target_link_libraries(test_${module} PRIVATE opencv_objdetect)
    add_dependencies(test_${module} mvreid_opencv_faces)
  endif()
  # The SIFT tests compare against OpenCV's own SIFT; the product reaches it through its plugin.
  if(module STREQUAL "features")
    target_link_libraries(test_${module} PRIVATE opencv_features2d)
  endif()
  # The bag import tests write their bags with librosbag; the product reads them through its plugin.
  if(module STREQUAL "rosbag" AND MVREID_HAVE_ROSBAG)
    target_link_libraries(test_${module} PRIVATE mvreid_librosbag)
  endif()
  # The programs under test keep their parts-model cache in the build tree, never in the user's:
  # a separate property, as gtest_discover_tests keeps only the first entry of an ENVIRONMENT list.
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module}
                       ENVIRONMENT "MVREID_CLI=$<TARGET_FILE:mvreid>"
                       ENVIRONMENT_MODIFICATION "XDG_CACHE_HOME=set:${CMAKE_BINARY_DIR}/test-cache")
endforeach()

# The MPI tests of the CLI (tests/app/mpi_cli_test.cpp) exist only in a build with MPI.
if(MVREID_MPI)
  set_source_files_properties(app/mpi_cli_test.cpp PROPERTIES COMPILE_DEFINITIONS MVREID_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

if(MVREID_BUILD_GUI)
  # Qt Test's own 300 s limit per function fails the studio's kill test (a hundred start-ups)
  # on a loaded machine; ctest's --timeout stays the bound.
  set(gui_env "QT_QPA_PLATFORM=xcb;MVREID_CLI=$<TARGET_FILE:mvreid>;QTEST_FUNCTION_TIMEOUT=900000")
  if(MVREID_RENDER_TEST_ENV)
    list(APPEND gui_env "${MVREID_RENDER_TEST_ENV}")
  endif()
  file(GLOB widget_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*_test.cpp)
  foreach(src ${widget_tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    mvreid_use_pch(${name} widgets)
    target_link_libraries(${name} PRIVATE mvreid_widgets mvreid_test_support Qt6::Test)
    # The studio binary itself, for tests that run it in a child process.
    target_compile_definitions(${name} PRIVATE MVREID_STUDIO_PATH="$<TARGET_FILE:mvreid-studio>")
    add_dependencies(${name} mvreid-studio)
    add_test(NAME widgets.${name} COMMAND ${name})
    # One virtual display for the whole suite: two GUI tests at once steal each other's focus.
    set_tests_properties(widgets.${name} PROPERTIES LABELS gui RESOURCE_LOCK x_display
      ENVIRONMENT "${gui_env}")
  endforeach()
endif()

if(MVREID_BUILD_BENCHMARKS)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE mvreid_core mvreid_test_support benchmark::benchmark)
    mvreid_use_pch(${name} tests)
  endforeach()
endif()

# No installed binary may load Qt5 (Debian's VTK GUISupportQt and OpenCV highgui do).
add_test(NAME install.no_qt5_in_binaries
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/CheckNoQt5.cmake)
