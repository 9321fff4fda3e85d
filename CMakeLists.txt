cmake_minimum_required(VERSION 3.25)
project(pipelens LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# The model must compute what llvmpipe computes: no fast-math, no contraction of
# a*b+c into an FMA except where the stage code asks for std::fma explicitly.
add_compile_options(-Wall -Wextra -ffp-contract=off)
# core/model/lanes.h passes 8-lane vectors between inline functions; GCC warns
# that their calling convention differs between SSE and AVX builds, which only
# matters across a library boundary compiled both ways (never the case here).
add_compile_options(-Wno-psabi)

# Every dependency comes from a Debian package (README.md lists them); nothing is
# downloaded at build time.
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Where the running program finds shaders/ and lessons/ (overridable with
# PIPELENS_DATA_DIR at run time).
set(PIPELENS_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

enable_testing()
add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(bench)  # Google Benchmark frame timings; built, not run by ctest
