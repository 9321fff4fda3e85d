# fuzz/: libFuzzer targets for the loaders, and a replay program for their
# regression inputs (tests/data/fuzz/<target>/).
#
#  - Always: fuzz_replay_gltf, fuzz_replay_glb, fuzz_replay_lesson — the same entry
#    points with a plain main() (replay_main.cpp), run by ctest in every build
#    (label fuzz-replay), so the GCC build and the sanitizer build replay every
#    saved crash.
#  - With -DPIPELENS_FUZZ=ON and clang (build-fuzz/, made by `./dev.sh fuzz`):
#    fuzz_gltf, fuzz_glb, fuzz_lesson linked with libFuzzer, their seed corpora
#    generated from the repo's own files (make_seeds.py), and a short
#    deterministic run of each as ctest label `fuzz`.
#  - fuzz_shader_test: the .shader_test parser (core/shader_test), seeds from the
#    hand-written files in tests/data/shader_test (piglit's own are not vendored).

set(PIPELENS_FUZZ_TARGETS gltf glb lesson shader_test)
set(PIPELENS_FUZZ_DATA ${CMAKE_SOURCE_DIR}/tests/data/fuzz)

function(pipelens_fuzz_sources target out)
  if(target STREQUAL "lesson")
    set(${out} fuzz_lesson.cpp fuzz_input.cpp PARENT_SCOPE)
  elseif(target STREQUAL "shader_test")
    set(${out} fuzz_shader_test.cpp fuzz_input.cpp PARENT_SCOPE)
  else()
    set(${out} fuzz_gltf.cpp fuzz_input.cpp PARENT_SCOPE)
  endif()
endfunction()

function(pipelens_fuzz_setup exe target)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(target STREQUAL "lesson")
    target_link_libraries(${exe} PRIVATE pipelens_lesson)
  elseif(target STREQUAL "shader_test")
    target_link_libraries(${exe} PRIVATE pipelens_shader_test)
  else()
    target_compile_definitions(${exe} PRIVATE PIPELENS_FUZZ_TARGET="${target}")
    target_link_libraries(${exe} PRIVATE pipelens_scene)
  endif()
endfunction()

# The replay programs (any compiler; not in build-fuzz, whose fuzz_<target>
# binaries replay files given on their command line themselves).
if(NOT PIPELENS_FUZZ)
foreach(t IN LISTS PIPELENS_FUZZ_TARGETS)
  pipelens_fuzz_sources(${t} srcs)
  add_executable(fuzz_replay_${t} replay_main.cpp ${srcs})
  pipelens_fuzz_setup(fuzz_replay_${t} ${t})
  # Saved regression inputs; those that still crash on this branch are listed in
  # known_crashes.txt (with the fix that removes them) and skipped.
  add_test(NAME fuzz_replay_${t}
           COMMAND fuzz_replay_${t} --skip ${PIPELENS_FUZZ_DATA}/known_crashes.txt ${PIPELENS_FUZZ_DATA}/${t})
  set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS fuzz-replay TIMEOUT 300)
endforeach()
return()
endif()

# The libFuzzer targets. The top CMakeLists compiles everything with
# -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow in this mode.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(seed_roots_gltf ${CMAKE_SOURCE_DIR}/tests/data/gltf ${CMAKE_SOURCE_DIR}/lessons)
set(seed_roots_glb ${seed_roots_gltf})
set(seed_roots_lesson ${CMAKE_SOURCE_DIR}/lessons ${CMAKE_SOURCE_DIR}/tests/data/lessons/bad)
set(dict_gltf ${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict)
set(dict_glb ${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict)
set(dict_lesson ${CMAKE_CURRENT_SOURCE_DIR}/lesson.dict)
set(seed_roots_shader_test ${CMAKE_SOURCE_DIR}/tests/data/shader_test)
set(dict_shader_test ${CMAKE_CURRENT_SOURCE_DIR}/shader_test.dict)
# Inputs per target in the ctest run, with a fixed -seed so the run is the same
# length every time. Measured on this 2-core machine: 40000 gltf inputs in 33 s,
# 50000 glb in 124 s (the corpus grows larger binary inputs), 15000 lesson in
# 25 s; with these counts 23 s, 32 s and 84 s (138 s for the label) — about a
# minute each. Under load from other builds a run was up to ten times slower,
# hence the 15-minute test timeout.
set(PIPELENS_FUZZ_CI_RUNS_gltf 60000 CACHE STRING "libFuzzer -runs for fuzz_gltf's ctest run")
set(PIPELENS_FUZZ_CI_RUNS_glb 25000 CACHE STRING "libFuzzer -runs for fuzz_glb's ctest run")
set(PIPELENS_FUZZ_CI_RUNS_lesson 30000 CACHE STRING "libFuzzer -runs for fuzz_lesson's ctest run")
# fuzz_shader_test: 60000 inputs took 322 s on this machine under load (a GL run and other builds); 20000 keeps it near the others.
set(PIPELENS_FUZZ_CI_RUNS_shader_test 20000 CACHE STRING "libFuzzer -runs for fuzz_shader_test's ctest run")

foreach(t IN LISTS PIPELENS_FUZZ_TARGETS)
  pipelens_fuzz_sources(${t} srcs)
  add_executable(fuzz_${t} ${srcs})
  pipelens_fuzz_setup(fuzz_${t} ${t})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${t})
  file(GLOB_RECURSE seed_inputs CONFIGURE_DEPENDS ${seed_roots_${t}})
  add_custom_command(OUTPUT ${seeds}.made
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py ${t} ${seeds} ${seed_roots_${t}}
    COMMAND ${CMAKE_COMMAND} -E touch ${seeds}.made
    DEPENDS make_seeds.py ${seed_inputs}
    COMMENT "seed corpus for fuzz_${t}")
  add_custom_target(fuzz_${t}_seeds ALL DEPENDS ${seeds}.made)
  add_dependencies(fuzz_${t} fuzz_${t}_seeds)
  add_test(NAME fuzz_${t}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${t}> ${seeds} ${dict_${t}}
                   ${CMAKE_CURRENT_BINARY_DIR}/ci/${t} runs ${PIPELENS_FUZZ_CI_RUNS_${t}})
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
