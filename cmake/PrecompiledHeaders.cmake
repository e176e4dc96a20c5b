# Precompiled headers. Most of a source's compile time is spent parsing the same third-party
# headers (OpenCV, Eigen, nlohmann::json, GoogleTest, Qt), so each kind of target reuses one
# header precompiled once: core (the standard library, Eigen, OpenCV, JSON), tests (core's and
# GoogleTest) and widgets (core's and Qt). The reusers add compile definitions of their own but
# never change the language, optimisation, PIC or sanitizer flags (all set project-wide), which
# both GCC and clang require of a precompiled header they load. The libFuzzer targets add
# -fsanitize=fuzzer and keep parsing the headers themselves.
# On by default for clang only (the sanitizer build, the longer of CI's two, measured 15 % less
# CPU per source): GCC spends its time instantiating and optimising rather than parsing (9 %
# less), and GCC 12 then reports libstdc++'s false -Warray-bounds and -Wstringop-overflow from
# the precompiled code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(mvreid_pch_default ON)
else()
  set(mvreid_pch_default OFF)
endif()
option(MVREID_PCH "Precompile the third-party headers most sources include" ${mvreid_pch_default})

set(mvreid_pch_core_headers
  <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
  <set> <string> <string_view> <vector>
  <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp> <opencv2/core.hpp> <opencv2/imgproc.hpp>)

# The target that owns the precompiled header of one kind: an object library whose only
# source is empty, linked to exactly what the header needs (core's libraries and the kind's own).
function(mvreid_pch_owner kind)
  cmake_parse_arguments(P "" "" "HEADERS;LIBS" ${ARGN})
  set(owner mvreid_pch_${kind})
  add_library(${owner} OBJECT ${CMAKE_SOURCE_DIR}/cmake/pch_owner.cpp)
  target_link_libraries(${owner} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json opencv_core opencv_imgproc ${P_LIBS})
  target_precompile_headers(${owner} PRIVATE ${mvreid_pch_core_headers} ${P_HEADERS})
endfunction()

# mvreid_use_pch(target core|tests|widgets)
function(mvreid_use_pch target kind)
  if(NOT MVREID_PCH)
    return()
  endif()
  if(NOT TARGET mvreid_pch_${kind})
    if(kind STREQUAL "core")
      mvreid_pch_owner(core)
    elseif(kind STREQUAL "tests")
      mvreid_pch_owner(tests HEADERS <gtest/gtest.h> <gmock/gmock.h> LIBS GTest::gtest GTest::gmock)
    elseif(kind STREQUAL "widgets")
      # Class headers, not the module headers: <QtGui> includes OpenGL's headers, which VTK's
      # GLEW must precede.
      mvreid_pch_owner(widgets
        HEADERS <QObject> <QString> <QWidget> <QCoreApplication> <QFileInfo> <QImage> <QPainter> <QTimer>
                <QLabel> <QPushButton> <QToolButton> <QCheckBox> <QComboBox> <QLineEdit> <QHBoxLayout>
                <QVBoxLayout> <QHeaderView> <QTableWidget> <QMessageBox> <QFileDialog>
        LIBS Qt6::Core Qt6::Gui Qt6::Widgets)
    else()
      message(FATAL_ERROR "mvreid_use_pch: unknown kind ${kind}")
    endif()
  endif()
  target_precompile_headers(${target} REUSE_FROM mvreid_pch_${kind})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    # The header is precompiled as library code (-fPIC); clang refuses it in sources compiled
    # as executable code (-fPIE), so the programs' own sources are compiled as library code too.
    target_compile_options(${target} PRIVATE -fPIC)
  endif()
endfunction()
