# core/scene: the scene a lesson draws — plain data, procedural meshes, the
# built-in scenes, and the checked glTF loader. No GL, no ImGui.
add_library(pipelens_scene STATIC
  scene.cpp
  procedural.cpp
  builtin_scenes.cpp
  gltf_loader.cpp
  gltf_file.cpp
  gltf_json_shape.cpp
  gltf_accessors.cpp
  gltf_nodes.cpp
  gltf_materials.cpp
  gltf_textures.cpp
  gltf_lights_cameras.cpp
  gltf_unsupported.cpp
)
target_link_libraries(pipelens_scene
  PUBLIC pipelens_base pipelens_texture glm::glm
  # tinygltf and its JSON parser stay private: nothing in scene/*.h exposes them.
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
