# The model engine: the pipeline on the CPU, one file per stage, in order.
add_library(pipelens_model STATIC
  shading.cpp
  stage1_vertex.cpp
  stage2_clip.cpp
  stage3_viewport.cpp
  stage4_raster.cpp
  stage5_interpolate.cpp
  stage5_slots.cpp
  stage6_fragment.cpp
  stage6_texture.cpp
  stage7_output.cpp
  parallel.cpp
  model_engine.cpp
  assembly.cpp
  record_source.cpp
  pixel_candidates.cpp
  shader_draw.cpp
  lit_shaders.cpp
)
target_link_libraries(pipelens_model PUBLIC pipelens_base pipelens_uniforms pipelens_texture Threads::Threads)
# The per-fragment stages are the hot loop of every re-render in the front end:
# -O3 measured 8% fewer instructions than -O2 on the sphere (callgrind), and
# -fno-math-errno lets sqrt be one instruction (errno is never read). Numerics
# are unchanged: -ffp-contract=off still forbids fused multiply-adds.
target_compile_options(pipelens_model PRIVATE -O3 -fno-math-errno)

# A scene drawn with any GLSL pair on the interpreter (issue 11): the model's
# stages 1 and 6 as the GLSL itself.
add_library(pipelens_model_shaders STATIC scene_shaders.cpp)
target_link_libraries(pipelens_model_shaders PUBLIC pipelens_model pipelens_shader)
target_include_directories(pipelens_model_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
