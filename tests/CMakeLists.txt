find_package(GTest CONFIG REQUIRED)
find_package(X11 REQUIRED)
include(GoogleTest)

# One test executable per layer; each test case runs as its own ctest test.
function(agewalk_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main agewalk_warnings)
  target_compile_definitions(${name} PRIVATE
    AGEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AGEWALK_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/data/reference"
    AGEWALK_BINARY_DIR="${PROJECT_BINARY_DIR}"
    AGEWALK_CLI="$<TARGET_FILE:agewalk-cli>")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
endfunction()

agewalk_test(engine_tests
  SOURCES engine/test_body.cpp engine/test_laws.cpp engine/test_pattern.cpp engine/test_profile.cpp
          engine/test_speed_law.cpp engine/test_walker.cpp engine/test_layers.cpp engine/test_path.cpp
          engine/test_walk_cycle.cpp engine/test_jobs.cpp
  LIBS agewalk_engine)

agewalk_test(analysis_tests
  SOURCES analysis/test_age.cpp analysis/test_export.cpp analysis/test_fuzz_regressions.cpp analysis/test_reference.cpp
          analysis/test_spatiotemporal.cpp analysis/test_com_phases.cpp analysis/test_realised_gait.cpp analysis/test_valid_range.cpp
          analysis/test_kinetics.cpp analysis/test_c3d_import.cpp analysis/test_lab_subject.cpp analysis/test_population.cpp
  LIBS agewalk_analysis)

agewalk_test(viz_tests
  SOURCES viz/test_render.cpp viz/test_baselines.cpp viz/test_views.cpp viz/test_contact_sheet.cpp viz/test_pixels.cpp viz/test_strobe.cpp
  LIBS agewalk_viz)
vtk_module_autoinit(TARGETS viz_tests MODULES ${AGEWALK_VTK})

agewalk_test(cli_tests
  SOURCES cli/test_cli.cpp cli/test_hardening.cpp cli/test_render_cli.cpp cli/test_commands.cpp
  LIBS agewalk_cli_commands)
vtk_module_autoinit(TARGETS cli_tests MODULES ${AGEWALK_VTK})
add_dependencies(cli_tests agewalk-cli)

# test_walker.cpp replaces operator new/delete (malloc/free) to count allocations; GCC's inliner then
# mistakes the matched pair for a mismatch.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(engine/test_walker.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)
endif()

# The desktop app: widget tests (Qt Test + GoogleTest) with a main that creates the QApplication.
add_executable(qt_ui_tests qt_ui/test_app.cpp)
target_link_libraries(qt_ui_tests PRIVATE agewalk_qt_ui Qt5::Test GTest::gtest X11::X11 agewalk_warnings)
target_compile_definitions(qt_ui_tests PRIVATE AGEWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AGEWALK_BINARY_DIR="${PROJECT_BINARY_DIR}" AGEWALK_APP="$<TARGET_FILE:agewalk>")
vtk_module_autoinit(TARGETS qt_ui_tests MODULES ${VTK_LIBRARIES})
add_dependencies(qt_ui_tests agewalk)
# One at a time: windows of two test processes on one X server would take each other's keyboard focus.
# The panels as pictures (the default under software OpenGL), then as QVTKOpenGLNativeWidgets (with a GPU).
gtest_discover_tests(qt_ui_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300 RESOURCE_LOCK x_keyboard_focus SKIP_RETURN_CODE 77)
gtest_discover_tests(qt_ui_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "OpenGLWidgets." EXTRA_ARGS --views=opengl
  PROPERTIES TIMEOUT 300 RESOURCE_LOCK x_keyboard_focus SKIP_RETURN_CODE 77)
