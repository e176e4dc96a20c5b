# Default settings and icons; installed with the program (desktop entry, AppStream metainfo).
set(MVREID_RESOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
if(MVREID_BUILD_GUI)
  install(FILES icons/mvreid-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES mvreid-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES io.github.mvreid.studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES default_settings.ini DESTINATION ${CMAKE_INSTALL_DATADIR}/mvreid)
endif()
