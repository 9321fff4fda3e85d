# core/study: the speed/accuracy study (issue 5) — exact references, the model's
# varyings read out per pixel, timing, Pareto fronts, the error budget, charts.
add_library(pipelens_study STATIC
  reference.cpp
  readout.cpp
  study.cpp
  chart.cpp
  sweeps.cpp
)
target_link_libraries(pipelens_study PUBLIC pipelens_model pipelens_scene PRIVATE PkgConfig::STB)
