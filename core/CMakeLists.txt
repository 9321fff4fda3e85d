# core: the pipeline as libraries. Nothing here includes ImGui; only gl/ includes GL.
add_library(pipelens_base STATIC
  render_settings.cpp
  framebuffer_formats.cpp
  data_paths.cpp
  trace/trace.cpp
  trace/trace_steps.cpp
  compare/frame_compare.cpp
  trace/trace_json.cpp
  util/png.cpp
  util/file_fence.cpp
  util/json_depth.cpp
  util/safe_text.cpp
  util/write_file.cpp
  shader_pair.cpp
)
target_include_directories(pipelens_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipelens_base PUBLIC glm::glm PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::STB)
target_compile_definitions(pipelens_base PRIVATE PIPELENS_SOURCE_DATA_DIR="${PIPELENS_SOURCE_DATA_DIR}"
                                               PIPELENS_INSTALL_DATA_FROM_BIN="${PIPELENS_INSTALL_DATA_FROM_BIN}")

add_subdirectory(texture)
add_subdirectory(scene)
add_subdirectory(lesson)

# The uniforms both engines draw with, worked out from a scene.
add_library(pipelens_uniforms STATIC uniforms.cpp)
target_link_libraries(pipelens_uniforms PUBLIC pipelens_scene)

add_subdirectory(model)
add_subdirectory(shader/builtins)
add_subdirectory(shader_test)
add_subdirectory(gl)
add_subdirectory(study)
# The GLSL interpreter (glslang's AST lowered to lane instructions; calls shader/builtins).
add_subdirectory(shader)
