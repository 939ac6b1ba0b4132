# cli: agewalk-cli, the headless front end (no Qt).
find_package(CLI11 REQUIRED)
add_executable(agewalk-cli main.cpp)
target_compile_definitions(agewalk-cli PRIVATE AGEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(agewalk-cli PRIVATE agewalk_viz CLI11::CLI11 agewalk_warnings)
vtk_module_autoinit(TARGETS agewalk-cli MODULES ${AGEWALK_VTK})
