# core/shader_test: piglit's .shader_test format (parser, the engine-independent
# run and probes) and the model engine's side of a run behind the interpreter's
# seam (model_seam.h). No GL here: the GL side is core/gl/gl_shader_test.
add_library(pipelens_shader_test STATIC
  shader_test.cpp
  shader_test_lexing.cpp
  shader_test_run.cpp
  model_shader_test.cpp
  model_seam_link.cpp   # where the interpreter is wired in
)
target_link_libraries(pipelens_shader_test PUBLIC pipelens_base PRIVATE pipelens_shader pipelens_model)
