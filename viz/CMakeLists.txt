# viz: VTK scenes, offscreen rendering and video export (OpenCV). No Qt.
add_library(agewalk_viz STATIC renderer.cpp video.cpp)
find_package(Threads REQUIRED)
target_link_libraries(agewalk_viz PUBLIC agewalk_analysis ${VTK_LIBRARIES} ${OpenCV_LIBS} Threads::Threads
  PRIVATE agewalk_warnings)
target_include_directories(agewalk_viz SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
vtk_module_autoinit(TARGETS agewalk_viz MODULES ${VTK_LIBRARIES})
