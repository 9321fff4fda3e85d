find_package(GTest REQUIRED)
include(GoogleTest)

# Model-engine unit tests: context-free, one file per stage.
add_executable(test_model
  model_vertex_test.cpp
  model_clip_test.cpp
  model_raster_test.cpp
  model_interpolate_test.cpp
  model_shading_test.cpp
  model_lights_test.cpp
  model_output_test.cpp
  model_lanes_test.cpp
  model_powf_lanes_test.cpp
  model_engine_test.cpp
  texture_trace_test.cpp
)
target_link_libraries(test_model PRIVATE pipelens_model pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_model PROPERTIES LABELS model)

# drawWithShaders: the twin of the lit shaders through it gives renderModel's
# frames bit for bit (model), and hand-written executors against the same GLSL
# on llvmpipe (gl: skips without an OSMesa context).
add_executable(test_shader_draw
  model_shader_draw_test.cpp
)
target_link_libraries(test_shader_draw PRIVATE pipelens_lesson pipelens_model pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_shader_draw PROPERTIES LABELS model)
add_executable(test_gl_shader_draw
  gl_shader_draw_test.cpp
)
target_link_libraries(test_gl_shader_draw PRIVATE pipelens_gl pipelens_model pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_gl_shader_draw PROPERTIES LABELS gl)

# Any shader pair through both engines (issue 11): the interpreter running the
# lit shaders equals the twin bit for bit (model) and records β at a pixel; the
# toon and pattern shaders of tests/data/shaders and the lit shaders on the
# interpreter against llvmpipe, compile errors at their line (gl).
add_executable(test_scene_shaders
  model_scene_shaders_test.cpp
)
target_link_libraries(test_scene_shaders PRIVATE pipelens_lesson pipelens_model_shaders pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_scene_shaders PROPERTIES LABELS "model;shader")
add_executable(test_gl_user_shaders
  gl_user_shaders_test.cpp
)
target_link_libraries(test_gl_user_shaders PRIVATE pipelens_gl pipelens_lesson pipelens_model_shaders pipelens_scene
                      GTest::gtest_main)
target_compile_definitions(test_gl_user_shaders PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_gl_user_shaders PROPERTIES LABELS "gl;shader")

# Scene tests: procedural meshes, built-in scenes, the glTF loader.
add_executable(test_scene
  scene_procedural_test.cpp
  scene_gltf_test.cpp
  scene_gltf_limits_test.cpp
  scene_gltf_texture_test.cpp
  scene_gltf_unsupported_test.cpp
  util_text_test.cpp
)
# The model engine draws the non-finite-position files (scene_gltf_limits_test).
target_link_libraries(test_scene PRIVATE pipelens_scene pipelens_model PkgConfig::STB GTest::gtest_main)
# gltf_load_rss: one load in a fresh process, for the peak-memory bounds.
add_executable(gltf_load_rss gltf_load_rss.cpp)
target_link_libraries(gltf_load_rss PRIVATE pipelens_scene)
add_dependencies(test_scene gltf_load_rss)
target_compile_definitions(test_scene PRIVATE
  PIPELENS_GLTF_SAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/data/gltf"
  PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PIPELENS_GLTF_LOAD_RSS="$<TARGET_FILE:gltf_load_rss>")
gtest_discover_tests(test_scene PROPERTIES LABELS scene)

# GL tests: need an OSMesa context; they skip cleanly where none can be made.
add_executable(test_gl
  gl_engine_test.cpp
  gl_fill_rule_test.cpp
  gl_model_raster_test.cpp
  gl_depth_test.cpp
  gl_probe_pass_test.cpp
)
target_link_libraries(test_gl PRIVATE pipelens_gl pipelens_model pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_gl PROPERTIES LABELS gl)

# piglit's .shader_test format: the parser, probes and the model side's draw
# calls (context-free), and the GL side on hand-written files (tests/data/shader_test).
add_executable(test_shader_test shader_test_parse_test.cpp)
target_link_libraries(test_shader_test PRIVATE pipelens_shader_test GTest::gtest_main)
gtest_discover_tests(test_shader_test PROPERTIES LABELS shadertest)
add_executable(test_gl_shader_test gl_shader_test_test.cpp)
target_link_libraries(test_gl_shader_test PRIVATE pipelens_gl GTest::gtest_main)
target_compile_definitions(test_gl_shader_test PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_gl_shader_test PROPERTIES LABELS gl)

# piglit's own shader tests, a fixed sample (every Nth of the sorted selection)
# on both engines: tests/piglit_sample_test.py says what is asserted. The files
# come from Debian's piglit package (./dev.sh piglit-fetch); absent, it skips.
set(PIPELENS_PIGLIT_ROOT "$ENV{PIPELENS_PIGLIT_ROOT}" CACHE PATH
    "piglit's folder holding tests/spec and generated_tests/spec (./dev.sh piglit-fetch prints it)")
set(PIPELENS_PIGLIT_SAMPLE_EVERY 50 CACHE STRING "the piglit sample: every Nth selected file")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME piglit_sample
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/piglit_sample_test.py $<TARGET_FILE:pipelens>
                 "${PIPELENS_PIGLIT_ROOT}" ${CMAKE_CURRENT_SOURCE_DIR}/data/shader_test/llvmpipe_exceptions.txt
                 ${PIPELENS_PIGLIT_SAMPLE_EVERY} ${CMAKE_CURRENT_BINARY_DIR}/piglit)
set_tests_properties(piglit_sample PROPERTIES LABELS piglit SKIP_RETURN_CODE 77 TIMEOUT 1200)

# Model against GL on whole scenes.
add_executable(test_agreement
  agreement_test.cpp
  texture_agreement_test.cpp
)
target_link_libraries(test_agreement PRIVATE pipelens_gl pipelens_model pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_agreement PROPERTIES LABELS gl)

# The command line, run as a user would.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:pipelens>)
set_tests_properties(cli PROPERTIES LABELS cli)

# Lessons: loading and validation (tests/data/lessons/bad), parameters, checks and
# equations; and every lesson in lessons/ held model against GL (GL parts skip
# without an OSMesa context).
add_executable(test_lesson
  lesson_load_test.cpp
  lesson_hostile_test.cpp
  lesson_lessons_test.cpp
  lesson_texture_test.cpp
  model_pixel_trace_test.cpp
  model_frame_records_test.cpp
)
target_link_libraries(test_lesson PRIVATE pipelens_lesson_check pipelens_gl pipelens_model GTest::gtest_main)
target_compile_definitions(test_lesson PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_lesson PROPERTIES LABELS lesson DISCOVERY_TIMEOUT 60)

# The speed/accuracy study (core/study): references, methods, readout, charts.
add_executable(test_study
  study_reference_test.cpp
  study_method_test.cpp
  study_sweeps_test.cpp
)
target_link_libraries(test_study PRIVATE pipelens_study GTest::gtest_main)
gtest_discover_tests(test_study PROPERTIES LABELS study)

# The front end's core and view models: the stepper's steps, partial frames and
# edge tests (trace_steps), the fragment inspector's rows. Context-free.
add_executable(test_gui
  trace_steps_test.cpp
  gui_inspector_test.cpp
  gui_recent_files_test.cpp
  gui_lesson_markdown_test.cpp
  gui_export_test.cpp
)
target_link_libraries(test_gui PRIVATE pipelens_gui pipelens_model pipelens_scene GTest::gtest_main)
gtest_discover_tests(test_gui PROPERTIES LABELS gui)

# The whole front end headless (OSMesa): presentation toggles, random input, clipping walk.
add_executable(test_gui_headless
  gui_headless_test.cpp
  gui_student_test.cpp
)
target_link_libraries(test_gui_headless PRIVATE pipelens_gui GTest::gtest_main)
target_include_directories(test_gui_headless PRIVATE /usr/include/imgui)
target_compile_definitions(test_gui_headless PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_definitions(test_gui_headless PRIVATE PIPELENS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
gtest_discover_tests(test_gui_headless PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# The Shader tab (issue 14): typed errors at their line on both engines, pairs from files, reflected uniforms.
add_executable(test_gui_shader_editor gui_shader_editor_test.cpp)
target_link_libraries(test_gui_shader_editor PRIVATE pipelens_gui GTest::gtest_main)
target_include_directories(test_gui_shader_editor PRIVATE /usr/include/imgui)
target_compile_definitions(test_gui_shader_editor PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_gui_shader_editor PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# Stability sweeps (issue 5): degenerate and extreme inputs, fixed seeds, bounded counts.
add_executable(test_stability
  stability_geometry_test.cpp
  stability_shading_test.cpp
)
target_link_libraries(test_stability PRIVATE pipelens_study GTest::gtest_main)
gtest_discover_tests(test_stability PROPERTIES LABELS stability)

# Frame and record comparison: every difference reported (compare, inspect --engine both).
add_executable(test_compare
  compare_test.cpp
)
target_link_libraries(test_compare PRIVATE pipelens_base GTest::gtest_main)
gtest_discover_tests(test_compare PROPERTIES LABELS compare)

# The corpus (issue 10): every real model in ../shared (gltf-real, gltf-samples),
# every built-in scene, every lesson and the depth-stress scene at far/near
# 10^2 … 10^7, both engines: same coverage, equal 24-bit depth, colour within 1/255.
# The models are read in place; without ../shared those cases skip and say why.
add_executable(test_corpus
  corpus_test.cpp
)
target_link_libraries(test_corpus PRIVATE pipelens_lesson pipelens_gl pipelens_model pipelens_scene GTest::gtest_main)
target_compile_definitions(test_corpus PRIVATE PIPELENS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
gtest_discover_tests(test_corpus PROPERTIES LABELS corpus DISCOVERY_TIMEOUT 60)

# The command line against careless input: checked writes (/dev/full), integer
# ranges, the frame-size cap for both engines, the tour's folder; --version, --help.
add_test(NAME cli_limits COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_limits_test.sh $<TARGET_FILE:pipelens>)
set_tests_properties(cli_limits PROPERTIES LABELS cli TIMEOUT 600)

# The install: cmake --install into a temporary prefix, then the installed program
# lists and renders with its own shaders and lessons (tests/install_test.sh).
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install PROPERTIES LABELS cli TIMEOUT 300)

# The GLSL interpreter (core/shader): operators, control flow, functions,
# reflection, recording, and lit.vert/lit.frag against the C++ twin.
add_executable(test_shader
  shader_operators_test.cpp
  shader_control_test.cpp
  shader_lit_test.cpp
  shader_front_test.cpp
  shader_unmasked_test.cpp
  shader_hoist_test.cpp
  shader_pure_calls_test.cpp
  shader_units_test.cpp
  shader_specialize_test.cpp
)
target_link_libraries(test_shader PRIVATE pipelens_shader pipelens_model pipelens_shader_test_model GTest::gtest_main)
target_compile_definitions(test_shader PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_shader PROPERTIES LABELS shader)

# The GLSL 4.50 §8 built-in functions on eight lanes (core/shader/builtins):
# values from the spec's definitions and by hand, one file per section.
add_executable(test_shader_builtins
  shader_builtins_common_test.cpp
  shader_builtins_geometric_test.cpp
  shader_builtins_matrix_test.cpp
  shader_builtins_glslang_test.cpp
)
# pipelens_model: the C++ twin of shading.glsl, which the functions lit.frag calls must match bit for bit.
target_link_libraries(test_shader_builtins PRIVATE pipelens_shader_builtins pipelens_model glslang::glslang-default-resource-limits GTest::gtest_main)
# Debian's glslang is built without RTTI: UBSan's vptr check (the sanitizer
# build) would need the typeinfo of glslang's AST node classes and fails to link.
set_source_files_properties(shader_builtins_glslang_test.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
gtest_discover_tests(test_shader_builtins PROPERTIES LABELS shader)

# core/texture alone: decoding, mip chains, the sampler's rules.
add_executable(test_texture texture_sampler_test.cpp texture_lanes_test.cpp)
target_link_libraries(test_texture PRIVATE pipelens_texture PkgConfig::STB GTest::gtest_main)
gtest_discover_tests(test_texture PROPERTIES LABELS model)

# The same table against llvmpipe: each function run by the real GLSL (transform
# feedback) and by the table on the same inputs; skips without an OSMesa context.
add_executable(test_shader_builtins_gl
  shader_builtins_llvmpipe_test.cpp
)
target_link_libraries(test_shader_builtins_gl PRIVATE pipelens_shader_builtins pipelens_gl pipelens_glad GTest::gtest_main)
gtest_discover_tests(test_shader_builtins_gl PROPERTIES LABELS "shader;gl")

# Lessons where the learner writes the shader (issue 14): right and wrong answers
# (tests/data/student) against lessons 12–14's references on both engines, and
# predict-then-reveal as data.
add_executable(test_student_lessons
  lesson_student_test.cpp
  lesson_predict_test.cpp
)
target_link_libraries(test_student_lessons PRIVATE pipelens_lesson_check pipelens_gl pipelens_model GTest::gtest_main)
target_compile_definitions(test_student_lessons PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_student_lessons PROPERTIES LABELS lesson DISCOVERY_TIMEOUT 60)
# The Line by line view (issue 14 item 2): the pick recorded on the interpreter,
# rows by hand for tests/data/shaders/loop_nan.*, the lit pair's β and GL's probe.
add_executable(test_gui_line_view gui_line_view_test.cpp)
target_link_libraries(test_gui_line_view PRIVATE pipelens_gui GTest::gtest_main)
target_compile_definitions(test_gui_line_view PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_gui_line_view PROPERTIES LABELS gui)
# glTF materials and the output stage (issue 12 item 3): alpha MASK/BLEND,
# doubleSided, mirrored winding, EXT_mesh_gpu_instancing, sRGB output — by hand,
# against llvmpipe value by value, and whole scenes on both engines.
add_executable(test_materials
  materials_test.cpp
)
target_link_libraries(test_materials PRIVATE pipelens_gl pipelens_model pipelens_scene GTest::gtest_main)
target_compile_definitions(test_materials PRIVATE PIPELENS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
gtest_discover_tests(test_materials PROPERTIES LABELS "gl;scene" DISCOVERY_TIMEOUT 60)

# The session as the window runs it (issue 13's latency): a new pick while
# stepping keeps the frame trace; a parameter change brings both views in one result.
add_executable(test_gui_session gui_session_test.cpp gui_frame_skip_test.cpp)
target_link_libraries(test_gui_session PRIVATE pipelens_gui GTest::gtest_main)
target_include_directories(test_gui_session PRIVATE /usr/include/imgui)
gtest_discover_tests(test_gui_session PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)

# The window's GL engine context on an X connection of its own (issue 13), under
# Xvfb when xvfb-run is there (skipped without a display otherwise).
add_executable(test_gui_glx_engine gui_glx_engine_test.cpp)
target_link_libraries(test_gui_glx_engine PRIVATE pipelens_gui GTest::gtest_main)
find_program(PIPELENS_XVFB_RUN xvfb-run)
if(PIPELENS_XVFB_RUN)
  add_test(NAME gui_glx_engine COMMAND ${PIPELENS_XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:test_gui_glx_engine>)
else()
  add_test(NAME gui_glx_engine COMMAND test_gui_glx_engine)
endif()
set_tests_properties(gui_glx_engine PROPERTIES LABELS gui TIMEOUT 300)
# Under AddressSanitizer the test passes, but LeakSanitizer then reports 112 bytes
# in two callocs whose stacks lie in "<unknown module>": a library of Mesa's GLX
# driver, unloaded before the leak check runs at exit, so no suppression by library
# name can match it (measured session 9). This test alone runs without the leak
# check; every memory-error check stays on (the other options as ./dev.sh asan's).
if(PIPELENS_SANITIZE)
  set_tests_properties(gui_glx_engine PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:exitcode=86:detect_stack_use_after_return=0:strict_string_checks=1")
endif()

# Issue 13 point 4 as walked in a real window (session 10): each defect found there, replayed headless.
add_executable(test_gui_desktop_walk gui_desktop_walk_test.cpp)
target_link_libraries(test_gui_desktop_walk PRIVATE pipelens_gui GTest::gtest_main)
target_include_directories(test_gui_desktop_walk PRIVATE /usr/include/imgui)
target_compile_definitions(test_gui_desktop_walk PRIVATE PIPELENS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_gui_desktop_walk PROPERTIES LABELS gui DISCOVERY_TIMEOUT 60)
