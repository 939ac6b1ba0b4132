# engine: the walking model. C++17, GLM and nlohmann-json only: no VTK, Qt or OpenCV.
file(GLOB AGEWALK_BUILTIN_DATA CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/data/patterns/*.json
  ${PROJECT_SOURCE_DIR}/data/profiles/*.json
  ${PROJECT_SOURCE_DIR}/data/speed_laws/*.json
  ${PROJECT_SOURCE_DIR}/data/marker_sets/*.json
  ${PROJECT_SOURCE_DIR}/data/populations/*.json)
agewalk_embed(${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp NAMESPACE agewalk::builtin FILES ${AGEWALK_BUILTIN_DATA})

add_library(agewalk_engine STATIC
  atomic_file.cpp
  body.cpp
  builtin.cpp
  jobs.cpp
  json_reader.cpp
  pattern.cpp
  profile.cpp
  speed_law.cpp
  subject.cpp
  age_model.cpp
  spline.cpp
  path.cpp
  walk_cycle.cpp
  walker.cpp foot_lock.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp)
target_include_directories(agewalk_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(agewalk_engine PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE agewalk_warnings)
target_compile_definitions(agewalk_engine PUBLIC GLM_FORCE_XYZW_ONLY)
