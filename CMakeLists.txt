cmake_minimum_required(VERSION 3.25)
project(pipelens VERSION 0.15.0 LANGUAGES C CXX)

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

# Sanitizer builds (.ci/run, ./dev.sh fuzz). PIPELENS_SANITIZE: the whole program
# and test suite with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# PIPELENS_FUZZ: clang only; the loaders and the libFuzzer targets in fuzz/
# (build-fuzz/). Every UBSan check is fatal (-fno-sanitize-recover), so a report
# fails the test that triggered it. GCC's -fsanitize=undefined does not check a
# double→float conversion that overflows; clang's float-cast-overflow does, so it
# is added where the compiler is clang.
option(PIPELENS_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(PIPELENS_FUZZ "build the libFuzzer targets in fuzz/ (clang; implies sanitizers)" OFF)
if(PIPELENS_SANITIZE OR PIPELENS_FUZZ)
  set(sanitizers address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(sanitizers ${sanitizers},float-cast-overflow)
  endif()
  if(PIPELENS_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "PIPELENS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
    endif()
    # Coverage for libFuzzer everywhere; only the fuzz targets link its main().
    set(sanitizers ${sanitizers},fuzzer-no-link)
  endif()
  add_compile_options(-fsanitize=${sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 with -fsanitize=address warns "may be used uninitialized" inside
    # libstdc++'s <regex> and <functional> (false positives; the GCC manual notes
    # sanitizers can cause them); without sanitizers the same code is clean.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=${sanitizers})
endif()

# Every dependency comes from a Debian package (README.md lists them); nothing is
# downloaded at build time.
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(glslang REQUIRED)  # the GLSL front end of core/shader (glslang-dev)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Where the running program finds shaders/ and lessons/ (core/data_paths.cpp):
# $PIPELENS_DATA_DIR, else the installed share/pipelens beside bin/, else this
# source tree.
include(GNUInstallDirs)
set(PIPELENS_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(PIPELENS_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/pipelens")
file(RELATIVE_PATH PIPELENS_INSTALL_DATA_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${PIPELENS_INSTALL_DATADIR}")

enable_testing()
add_subdirectory(core)
add_subdirectory(fuzz)   # fuzz targets (PIPELENS_FUZZ) and the replay of their regression inputs
if(PIPELENS_FUZZ)
  return()  # build-fuzz holds only the loaders and their fuzz targets
endif()
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(bench)  # Google Benchmark frame timings; built, not run by ctest
target_compile_definitions(pipelens PRIVATE PIPELENS_VERSION="${PROJECT_VERSION}")

# Install: the program, its shaders and its lessons (cmake --install build --prefix P
# gives P/bin/pipelens, P/share/pipelens/{shaders,lessons}; tests/install_test.sh).
install(TARGETS pipelens RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY shaders/ DESTINATION ${PIPELENS_INSTALL_DATADIR}/shaders)
install(DIRECTORY lessons/ DESTINATION ${PIPELENS_INSTALL_DATADIR}/lessons)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# A Debian package (cd build && cpack -G DEB). Its dependencies are worked out by
# dpkg-shlibdeps from the libraries the program links (libosmesa6, libglfw3,
# libtinygltf, libstdc++6, …), plus the font the front end loads by path.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pipelens)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "pipelens maintainers <pipelens@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "the OpenGL pipeline, run in the open: a CPU model and GL side by side")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # the program without its debug info (43 MB → a few)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
include(CPack)
