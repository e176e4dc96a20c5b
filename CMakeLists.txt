cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK exports VTK::mpi, which refers to MPI::MPI_C.
project(mvreid VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "People re-identification in calibrated multi-camera networks")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(MVREID_BUILD_GUI "Build the Qt6 studio and widgets" ON)
option(MVREID_BUILD_TESTS "Build the tests" ON)
option(MVREID_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(MVREID_NATIVE "Tune hot kernels for this CPU (-march=native)" OFF)
option(MVREID_SANITIZE "Build with Address and UndefinedBehavior sanitizers" OFF)
option(MVREID_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(MVREID_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Where the shared real data and models are (overridden at run time by MVREID_SHARED)")

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/PrecompiledHeaders.cmake)
include(cmake/FastLinker.cmake)

if(MVREID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Mesa unloads its software GL driver at exit, so LeakSanitizer sees the driver's live
  # allocations as leaks from an unknown module; kept loaded, they stay reachable. Tests that
  # render add this to their environment.
  find_file(MVREID_MESA_SWRAST swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri NO_DEFAULT_PATH)
  if(MVREID_MESA_SWRAST)
    set(MVREID_RENDER_TEST_ENV "LD_PRELOAD=${MVREID_MESA_SWRAST}")
  endif()
endif()
if(MVREID_FUZZ)
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(MVREID_NATIVE)
  add_compile_options(-march=native)
endif()

add_subdirectory(core)
if(MVREID_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)
if(MVREID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(MVREID_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
add_subdirectory(packaging)
