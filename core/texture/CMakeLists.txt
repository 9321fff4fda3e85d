# core/texture: images (stb_image), mip chains and the CPU sampler. No GL.
add_library(pipelens_texture STATIC
  image_decode.cpp
  mipmap.cpp
  sampler.cpp
)
target_include_directories(pipelens_texture PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(pipelens_texture PUBLIC pipelens_base PRIVATE PkgConfig::STB)
# The sampler runs for every textured fragment of a frame: built as the model's
# per-fragment stages are (core/model/CMakeLists.txt; numerics unchanged).
target_compile_options(pipelens_texture PRIVATE -O3 -fno-math-errno)
