# Qt Linguist translations of the studio: `cmake --build . --target update_translations` runs
# lupdate over the widgets and the studio's sources (then translations/fill_it.py fills the
# Italian phrase book); lrelease builds the .qm files, embedded under :/i18n into
# mvreid_studio_resources, which the studio links. Included from packaging/CMakeLists.txt.
# (The custom commands live in this directory, so they belong to a target defined here.)
if(NOT TARGET mvreid_studio_resources)
  return()
endif()
set(MVREID_TS_FILES
  ${CMAKE_SOURCE_DIR}/translations/mvreid_en.ts
  ${CMAKE_SOURCE_DIR}/translations/mvreid_it.ts)
# The options' texts are declared in core (MVREID_OPTION_TEXT, read as QT_TRANSLATE_NOOP).
file(GLOB mvreid_tr_sources CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/widgets/*.cpp ${CMAKE_SOURCE_DIR}/widgets/*.hpp ${CMAKE_SOURCE_DIR}/app/studio/*.cpp
  ${CMAKE_SOURCE_DIR}/core/*/*.cpp)
# Only the source root as include path: following PCL/VTK headers makes lupdate crawl for minutes.
qt_add_lupdate(mvreid_studio_resources TS_FILES ${MVREID_TS_FILES} SOURCES ${mvreid_tr_sources}
  INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}
  OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=MVREID_OPTION_TEXT)
qt_add_lrelease(mvreid_studio_resources TS_FILES ${MVREID_TS_FILES} QM_FILES_OUTPUT_VARIABLE mvreid_qm_files)
qt_add_resources(mvreid_studio_resources mvreid_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${mvreid_qm_files})
# Tests load the compiled Italian catalogue from here.
set(MVREID_QM_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "where lrelease writes the .qm files")
