# libmvreid_widgets: Qt6 widgets and the VTK/PCL 3D view. Uses core; core never uses it.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB widget_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(mvreid_widgets STATIC ${widget_sources})
mvreid_warnings(mvreid_widgets)
mvreid_use_pch(mvreid_widgets widgets)
target_include_directories(mvreid_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(mvreid_widgets PUBLIC mvreid_core
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::Svg Qt6::Concurrent
  mvreid_pcl ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS mvreid_widgets MODULES ${VTK_LIBRARIES})
# The shared real data, for the camera demo shown when no generated demo exists.
target_compile_definitions(mvreid_widgets PRIVATE MVREID_WIDGETS_SHARED_DIR="${MVREID_SHARED_DIR}")
