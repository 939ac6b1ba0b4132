# analysis: trials, gait events, metrics, normalisation, exports. Depends on engine only; never renders.
add_library(agewalk_analysis STATIC
  normative_fit.cpp
  reference_data.cpp
  spatiotemporal.cpp
  metrics.cpp
  trial.cpp)
target_link_libraries(agewalk_analysis PUBLIC agewalk_engine PRIVATE agewalk_warnings)
