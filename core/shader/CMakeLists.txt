# The GLSL interpreter: glslang's AST lowered to component instructions on
# eight lanes (docs/shader-interpreter.md). The built-in function table is
# its own library (builtins/).
add_library(pipelens_shader STATIC
  glsl_front_end.cpp
  lowering.cpp
  lowering_expressions.cpp
  lowering_control.cpp
  lowering_inline.cpp
  lowering_scope.cpp
  reflection.cpp
  execute.cpp
  compact.cpp
  specialize.cpp
  interpreter.cpp
  compatibility_state.cpp
  lit_program.cpp
)
target_link_libraries(pipelens_shader PUBLIC pipelens_base pipelens_uniforms pipelens_texture pipelens_shader_builtins glslang::glslang
                      glslang::glslang-default-resource-limits)
target_include_directories(pipelens_shader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The instruction loop is the hot path; -fno-math-errno as core/model.
target_compile_options(pipelens_shader PRIVATE -O3 -fno-math-errno)
# The threaded loop wants its own indirect jump at the end of every handler;
# GCC's cross-jumping and GCSE merge them back into one shared jump (as a
# switch), which the profile showed as a quarter of lit.frag's time.
set_source_files_properties(execute.cpp PROPERTIES COMPILE_OPTIONS "-fno-gcse;-fno-crossjumping")
# UBSan's vptr check needs the RTTI of every polymorphic class it sees called;
# Debian's glslang is built without RTTI (no typeinfo for TIntermNode & co.),
# so the check is off for this library only; the rest of UBSan stays on.
if(PIPELENS_SANITIZE OR PIPELENS_FUZZ)
  target_compile_options(pipelens_shader PRIVATE -fno-sanitize=vptr)
endif()
