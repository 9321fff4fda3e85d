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
# The model shades eight fragments at once (core/model/lanes.h). With AVX2 the
# eight lanes are one instruction; without it, two SSE ones (measured: the
# sphere at 1280×720 takes 12.2 ms with SSE2 and 10.2 ms with AVX2, and the
# frames are bit-identical: every lane operation is IEEE-rounded either way and
# -ffp-contract=off still forbids fused multiply-adds). The whole program is
# built for x86-64-v3 when the machine building it can run that, so every
# translation unit agrees on how lane vectors are passed.
option(PIPELENS_X86_64_V3 "build for x86-64-v3 (AVX2) when this CPU supports it" ON)
if(PIPELENS_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                        PIPELENS_CPU_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(PIPELENS_CPU_RUNS_X86_64_V3)
    add_compile_options(-march=x86-64-v3)
  endif()
endif()
# GCC notes that 8-lane vector arguments are passed differently with and
# without AVX; every unit here is built one way, so the note is noise.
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
