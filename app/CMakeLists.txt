# mvreid: the command line. Every app/cli/*.cpp registers its subcommands itself
# (see cli/command.hpp), so adding a subcommand touches no shared file. The subcommands are an
# object library so that a test can run the command line in its own process (tests/app).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(mvreid_cli OBJECT ${cli_sources})
mvreid_warnings(mvreid_cli)
mvreid_use_pch(mvreid_cli core)
target_include_directories(mvreid_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mvreid_cli PUBLIC mvreid_core CLI11::CLI11)
add_executable(mvreid main.cpp)
mvreid_warnings(mvreid)
target_link_libraries(mvreid PRIVATE mvreid_cli)
# libmvreid_mpi.so: MPI behind the C interface of cli/mpi_abi.h, loaded by cli/mpi_work_sharing.cpp
# only in a rank of an MPI job; found as the core's plugins are (beside the executable here).
if(MVREID_MPI)
  add_library(mvreid_mpi MODULE cli/plugin/mvreid_mpi.cpp)
  mvreid_warnings(mvreid_mpi)
  target_include_directories(mvreid_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mvreid_mpi PRIVATE MPI::MPI_C)
  set_target_properties(mvreid_mpi PROPERTIES CXX_VISIBILITY_PRESET hidden)
  install(TARGETS mvreid_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvreid)
  target_compile_definitions(mvreid_cli PRIVATE MVREID_HAVE_MPI=1 MVREID_MPI_BUILD_DIR="$<TARGET_FILE_DIR:mvreid_mpi>")
  add_dependencies(mvreid_cli mvreid_mpi)
endif()
install(TARGETS mvreid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(MVREID_BUILD_GUI)
  file(GLOB studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
  add_executable(mvreid-studio ${studio_sources})
  mvreid_warnings(mvreid-studio)
  mvreid_use_pch(mvreid-studio widgets)
  target_link_libraries(mvreid-studio PRIVATE mvreid_widgets)
  install(TARGETS mvreid-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  # The README's screenshots: `cmake --build <build> --target docs-screenshots` renders the
  # studio on a fresh demo into docs/screenshots/ (commit the PNGs it changes).
  add_custom_target(docs-screenshots
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:mvreid> -DSTUDIO=$<TARGET_FILE:mvreid-studio>
            -DWORK=${CMAKE_BINARY_DIR}/docs-demo -DOUT=${CMAKE_SOURCE_DIR}/docs/screenshots
            -DSHARED=${MVREID_SHARED_DIR} -DEXAMPLE=${CMAKE_SOURCE_DIR}/docs/examples/panoptic-annotations.json
            -P ${CMAKE_SOURCE_DIR}/cmake/DocsScreenshots.cmake
    DEPENDS mvreid mvreid-studio
    COMMENT "Rendering the studio screenshots of the README"
    VERBATIM)
endif()
