# analysis: trials, gait events, metrics, normalisation, exports. Depends on engine only; never renders.
add_library(agewalk_analysis STATIC
  normative_fit.cpp
  reference_data.cpp
  session.cpp
  spatiotemporal.cpp
  study.cpp
  export.cpp
  export_bvh.cpp
  export_mot.cpp
  export_c3d.cpp
  export_study.cpp
  kinetics.cpp
  c3d_file.cpp
  marker_set.cpp
  lab_subject.cpp
  population.cpp
  crowd.cpp
  trial_info.cpp
  marker_gait.cpp
  trial_compare.cpp
  metrics.cpp
  metric_table.cpp
  trial.cpp
  validation.cpp)
target_link_libraries(agewalk_analysis PUBLIC agewalk_engine PRIVATE agewalk_warnings)
# The leg's inverse dynamics run frames side by side in the vector registers (`#pragma omp simd`, no
# OpenMP runtime).
set_source_files_properties(kinetics.cpp PROPERTIES COMPILE_OPTIONS -fopenmp-simd)
