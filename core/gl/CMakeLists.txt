# core/gl: the GL engine. The only module that makes gl* calls.
#
# GL entry points come from a glad2 loader generated here, at build time, from
# the Khronos XML that python3-glad ships (--reproducible: nothing is fetched).
# The loader is filled through a getProcAddress function, so the same code runs
# under OSMesa (tests, headless) and under the app's GLFW context (STACK.md).
# Only core GL 4.5 is generated (--extensions= : none); the engine uses no extension.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(PIPELENS_GLAD_DIR "${CMAKE_CURRENT_BINARY_DIR}/glad")
add_custom_command(
  OUTPUT "${PIPELENS_GLAD_DIR}/src/gl.c" "${PIPELENS_GLAD_DIR}/include/glad/gl.h"
  COMMAND "${GLAD_EXECUTABLE}" --quiet --api gl:core=4.5 --extensions= --out-path "${PIPELENS_GLAD_DIR}" --reproducible c
  COMMENT "Generating the glad GL 4.5 core loader"
  VERBATIM)
add_library(pipelens_glad STATIC "${PIPELENS_GLAD_DIR}/src/gl.c")
target_include_directories(pipelens_glad PUBLIC "${PIPELENS_GLAD_DIR}/include")
set_target_properties(pipelens_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(pipelens_gl STATIC
  gl_context.cpp
  gl_context_osmesa.cpp
  gl_objects.cpp
  gl_program.cpp
  gl_engine.cpp
  gl_meshes.cpp
  gl_probe.cpp
  gl_raw_draw.cpp
  gl_textures.cpp
  gl_shader_test.cpp
  gl_user_program.cpp
)
target_include_directories(pipelens_gl PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(pipelens_gl
  PUBLIC pipelens_base pipelens_uniforms pipelens_shader_test
  # The trace's NDC and window positions use the model's §13.8 stage (GL does not return them).
  PRIVATE pipelens_model
  PRIVATE pipelens_glad PkgConfig::OSMESA)
