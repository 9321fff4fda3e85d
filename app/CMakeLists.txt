# app: the command line (and, later, the Dear ImGui front end). No pipeline math here.
add_executable(pipelens
  main.cpp
  cli_options.cpp
  cli_commands.cpp
  cli_scenes.cpp
)
target_link_libraries(pipelens PRIVATE pipelens_model pipelens_gl pipelens_scene pipelens_lesson_check)

# pipelens bench: the speed/accuracy study (issue 5) and --perf (issue 6).
target_sources(pipelens PRIVATE bench.cpp bench_study.cpp bench_perf.cpp)
target_link_libraries(pipelens PRIVATE pipelens_study)
