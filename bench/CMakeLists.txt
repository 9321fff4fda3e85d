# bench/: Google Benchmark timings of whole frames, model engine against GL engine,
# for comparing changes (build/bench/pipelens_benchmarks --benchmark_filter=…).
# Not a test: ctest does not run it (timings belong in a report, not an assertion),
# but it builds with everything else so that it cannot rot.
find_package(benchmark REQUIRED)
add_executable(pipelens_benchmarks pipelens_benchmarks.cpp)
target_link_libraries(pipelens_benchmarks PRIVATE pipelens_model pipelens_model_shaders pipelens_gl pipelens_scene pipelens_study pipelens_lesson benchmark::benchmark)
# Its gltf-<Name> cases read ../shared/gltf-real at run time (none when it is absent).
target_compile_definitions(pipelens_benchmarks PRIVATE PIPELENS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")

# The front end's update path (input → changed picture), headless at 1280x720.
add_executable(pipelens_gui_benchmarks gui_benchmarks.cpp)
target_link_libraries(pipelens_gui_benchmarks PRIVATE pipelens_gui benchmark::benchmark)

# The GLSL interpreter against the C++ twin on lit.frag / lit.vert, 8-lane batches.
add_executable(pipelens_shader_benchmarks shader_benchmarks.cpp)
target_link_libraries(pipelens_shader_benchmarks PRIVATE pipelens_shader pipelens_model benchmark::benchmark)

# Hashes of the model's frames over scenes, lessons and settings: diff its output
# before and after a change that must keep every frame to the bit.
add_executable(pipelens_frame_hashes frame_hashes.cpp)
target_link_libraries(pipelens_frame_hashes PRIVATE pipelens_model pipelens_scene pipelens_study pipelens_lesson)

# Issue 16's probe: the 1M-sphere model frame back to back, after a pause, after llvmpipe's draw.
add_executable(pipelens_pause_probe pause_probe.cpp)
target_link_libraries(pipelens_pause_probe PRIVATE pipelens_model pipelens_gl pipelens_scene pipelens_study)

# File ▸ export frame trace on a large scene, for time and peak memory (/usr/bin/time -v).
add_executable(pipelens_export_trace export_trace.cpp)
target_link_libraries(pipelens_export_trace PRIVATE pipelens_gui pipelens_study)
