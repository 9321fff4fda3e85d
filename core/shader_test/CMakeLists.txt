# core/shader_test: piglit's .shader_test format (parser, the engine-independent
# run and probes) and the model engine's side of a run behind the interpreter's
# seam (model_seam.h). No GL here: the GL side is core/gl/gl_shader_test.
add_library(pipelens_shader_test STATIC
  shader_test.cpp
  shader_test_lexing.cpp
  shader_test_run.cpp
  model_shader_test.cpp
)
target_link_libraries(pipelens_shader_test PUBLIC pipelens_base)

# Where the interpreter is wired in (model_seam_link): a library of its own, so
# the fuzz build (clang, fuzz targets only) compiles the parser without the
# interpreter and the model behind it.
add_library(pipelens_shader_test_model STATIC model_seam_link.cpp)
target_link_libraries(pipelens_shader_test_model PUBLIC pipelens_shader_test PRIVATE pipelens_shader pipelens_model)
