# core: the pipeline as libraries. Nothing here includes ImGui; only gl/ includes GL.
add_library(pipelens_base STATIC
  render_settings.cpp
  uniforms.cpp
  data_paths.cpp
  trace/trace.cpp
)
target_include_directories(pipelens_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pipelens_base PUBLIC glm::glm)
target_compile_definitions(pipelens_base PRIVATE PIPELENS_SOURCE_DATA_DIR="${PIPELENS_SOURCE_DATA_DIR}")

add_subdirectory(scene)
add_subdirectory(model)
add_subdirectory(gl)
