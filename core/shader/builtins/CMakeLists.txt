# The built-in functions of GLSL 4.50 §8 on eight lanes, one source per section
# (docs/glsl-builtins.md: what each gives where the spec leaves latitude).
add_library(pipelens_shader_builtins STATIC
  builtin_functions.cpp
  angle_trig.cpp
  exponential.cpp
  common.cpp
  common_bits.cpp
  packing.cpp
  geometric.cpp
  matrix.cpp
  relational.cpp
  integer.cpp
)
target_link_libraries(pipelens_shader_builtins PUBLIC pipelens_base glslang::glslang)
# As the model's per-fragment stages: -fno-math-errno lets sqrt, floor, trunc be
# one instruction (errno is never read); -ffp-contract=off still holds.
target_compile_options(pipelens_shader_builtins PRIVATE -O3 -fno-math-errno)
