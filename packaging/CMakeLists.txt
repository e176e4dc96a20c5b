# CPack and desktop integration: translations and resources embedded into the studio, a Debian
# package whose dependencies dpkg-shlibdeps computes from the installed binaries, and tests that
# validate the desktop entry and the AppStream metainfo and install the package into a
# temporary root.

if(MVREID_BUILD_GUI AND TARGET mvreid-studio)
  add_library(mvreid_studio_resources STATIC studio_resources.cpp)
  target_link_libraries(mvreid_studio_resources PRIVATE Qt6::Core)
  include(${CMAKE_SOURCE_DIR}/translations/Translations.cmake)
  qt_add_resources(mvreid_studio_resources mvreid_studio_files PREFIX /mvreid BASE ${CMAKE_SOURCE_DIR}/resources
    FILES ${CMAKE_SOURCE_DIR}/resources/icons/mvreid-studio.svg ${CMAKE_SOURCE_DIR}/resources/default_settings.ini)
  target_link_libraries(mvreid-studio PRIVATE mvreid_studio_resources)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME mvreid)
set(CPACK_PACKAGE_VENDOR "mvreid")
set(CPACK_PACKAGE_CONTACT "mvreid maintainers <mvreid@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/mvreid/mvreid")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "People re-identification in calibrated multi-camera networks
 mvreid estimates each person's 2D pose in every view, fuses the views into one 3D
 skeleton, describes the person at the reprojected joints and matches the signature
 against a gallery. The package holds the mvreid command line and the mvreid-studio
 desktop application.")
# Debian's own shared-library dependencies of every installed binary (Qt6, VTK, PCL, OpenCV...).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Libraries and plugins loaded at run time with dlopen, which dpkg-shlibdeps cannot see: matio
# for .mat files (pose/matio_library.cpp, by its soname libmatio.so.11), Qt's platform and SVG
# plugins. The project's own plugins are installed binaries, whose dependencies it does see.
set(MVREID_DLOPEN_DEPENDS libmatio11)
if(MVREID_BUILD_GUI)
  list(APPEND MVREID_DLOPEN_DEPENDS qt6-qpa-plugins libqt6svg6)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
endif()
string(JOIN ", " CPACK_DEBIAN_PACKAGE_DEPENDS ${MVREID_DLOPEN_DEPENDS})
include(CPack)

if(MVREID_BUILD_TESTS)
  find_program(MVREID_DESKTOP_FILE_VALIDATE desktop-file-validate)
  find_program(MVREID_APPSTREAMCLI appstreamcli)
  if(MVREID_DESKTOP_FILE_VALIDATE)
    add_test(NAME packaging.desktop_file_valid
      COMMAND ${MVREID_DESKTOP_FILE_VALIDATE} ${CMAKE_SOURCE_DIR}/resources/mvreid-studio.desktop)
    # Hints and warnings are printed but do not fail desktop-file-validate; make them fail here.
    set_tests_properties(packaging.desktop_file_valid PROPERTIES LABELS packaging FAIL_REGULAR_EXPRESSION "error|warning")
  endif()
  if(MVREID_APPSTREAMCLI)
    add_test(NAME packaging.metainfo_valid
      COMMAND ${MVREID_APPSTREAMCLI} validate --no-net --pedantic ${CMAKE_SOURCE_DIR}/resources/io.github.mvreid.studio.metainfo.xml)
    set_tests_properties(packaging.metainfo_valid PROPERTIES LABELS packaging)
  endif()
  add_test(NAME packaging.deb_installs_and_runs
    COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DGUI=${MVREID_BUILD_GUI}
            -DROSBAG=${MVREID_HAVE_ROSBAG} -DMPI=${MVREID_MPI}
            -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPackage.cmake)
  set_tests_properties(packaging.deb_installs_and_runs PROPERTIES LABELS "packaging;gui" TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;${MVREID_RENDER_TEST_ENV}")
endif()
