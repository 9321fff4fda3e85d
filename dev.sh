#!/usr/bin/env bash
# Set-up, build and run in one step, on a fresh Debian 12 machine or this one.
#   ./dev.sh run [ARGS]      the main job: `pipelens ARGS` (the GUI where there is a
#                            display; headless, it renders and inspects and says where)
#   ./dev.sh test            every test (ctest), headless
#   ./dev.sh build           only install what is missing and build
#   ./dev.sh asan            the whole test suite again on an AddressSanitizer +
#                            UndefinedBehaviorSanitizer build (build-asan/)
#   ./dev.sh fuzz-ci         the fuzz targets' short fixed-seed runs (ctest -L fuzz, build-fuzz/)
#   ./dev.sh fuzz [SECONDS]  each fuzz target for SECONDS (default 600), its corpus kept in
#                            build-fuzz/fuzz/long/<target>; crashes are saved there too
#   ./dev.sh package         the .deb (build/pipelens_<version>_<arch>.deb)
#   ./dev.sh piglit [ARGS]   every selected piglit shader test (spec/glsl-1.10 … 4.50) on both
#                            engines: build/piglit-full.csv and a summary line (long: ~15,000 files)
#   ./dev.sh piglit-fetch    only fetch piglit's .shader_test files (also done by test and piglit)
#
# piglit's .shader_test files are data, never vendored: `apt-get download piglit`
# (no root needed) into $PIPELENS_PIGLIT_DIR (default ~/.cache/pipelens/piglit),
# of which only the .shader_test files are extracted. The tests find them through
# the CMake cache variable PIPELENS_PIGLIT_ROOT, which this script sets.
# Installs missing Debian packages with apt-get (as root, or through sudo).
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake pkg-config python3
  libglfw3-dev libglm-dev libimgui-dev libosmesa6-dev libgl-dev libegl-dev libx11-dev
  libtinygltf-dev nlohmann-json3-dev libstb-dev python3-glad fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  glslang-dev glslang-tools # the GLSL front end of the model's shader interpreter (core/shader); glslang-dev's CMake config names /usr/bin/glslangValidator, which glslang-tools ships
  xvfb xauth imagemagick xdotool
  clang libclang-rt-14-dev  # the fuzz build: clang with libFuzzer and its sanitizers
  file dpkg-dev fakeroot    # cpack -G DEB: finding the program's library dependencies
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "dev.sh: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# configure_and_build DIR [CMAKE OPTIONS…] [-- TARGETS…]
configure_and_build() {
  local dir="$1"; shift
  local options=() targets=()
  while (($#)) && [ "$1" != "--" ]; do options+=("$1"); shift; done
  (($#)) && shift && targets=("$@")
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${options[@]}" >/dev/null
  if ((${#targets[@]})); then cmake --build "$dir" -j"$(nproc)" --target "${targets[@]}"
  else cmake --build "$dir" -j"$(nproc)"; fi
}

# The sanitizers' run-time options, for every program the tests start:
# halt_on_error (and the build's -fno-sanitize-recover) so the first report fails
# the test, with exit code 86 so that a test expecting "exit 1 on bad input" can
# tell a report from a refusal; the leak suppressions are explained in .ci/lsan.supp.
sanitizer_env() {
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:exitcode=86:detect_stack_use_after_return=0:strict_string_checks=1"
  export UBSAN_OPTIONS="halt_on_error=1:exitcode=86:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
}

fuzz_targets=(fuzz_gltf fuzz_glb fuzz_lesson fuzz_shader_test)
fuzz_build() {
  CC=clang CXX=clang++ configure_and_build build-fuzz -DPIPELENS_FUZZ=ON -- "${fuzz_targets[@]}"
}

# The piglit folder holding tests/ and generated_tests/, fetched once (idempotent:
# a marker file says the extraction finished).
piglit_cache="${PIPELENS_PIGLIT_DIR:-$HOME/.cache/pipelens/piglit}"
piglit_root() {
  local multiarch
  multiarch="$(gcc -print-multiarch 2>/dev/null || echo x86_64-linux-gnu)"
  echo "$piglit_cache/usr/lib/$multiarch/piglit"
}
fetch_piglit() {
  [ -f "$piglit_cache/.extracted" ] && [ -d "$(piglit_root)" ] && return 0
  mkdir -p "$piglit_cache"
  echo "dev.sh: fetching piglit's .shader_test files into $piglit_cache (apt-get download piglit)"
  if ! ls "$piglit_cache"/piglit_*.deb >/dev/null 2>&1; then
    (cd "$piglit_cache" && apt-get download piglit) || {
      echo "dev.sh: apt-get download piglit failed (is 'apt-get update' needed?); the piglit tests will skip"
      return 0; }
  fi
  local deb
  deb="$(ls "$piglit_cache"/piglit_*.deb | head -n 1)"
  dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$piglit_cache" --wildcards '*.shader_test'
  touch "$piglit_cache/.extracted"
}

what="${1:-run}"
[ $# -gt 0 ] && shift
case "$what" in
  run) configure_and_build build; exec ./build/app/pipelens "$@" ;;
  test)
    fetch_piglit
    configure_and_build build -DPIPELENS_PIGLIT_ROOT="$(piglit_root)"
    cd build && exec ctest --output-on-failure -j"$(nproc)" ;;
  piglit-fetch) fetch_piglit; echo "$(piglit_root)" ;;
  piglit)
    fetch_piglit
    configure_and_build build -DPIPELENS_PIGLIT_ROOT="$(piglit_root)" -- pipelens
    ./build/app/pipelens shader-test --list-selected "$(piglit_root)" > build/piglit-selected.txt
    status=0
    ./build/app/pipelens shader-test --files-from build/piglit-selected.txt --csv build/piglit-full.csv "$@" \
      > build/piglit-full.log || status=$?
    echo "dev.sh piglit: $(wc -l < build/piglit-selected.txt) files; lines in build/piglit-full.log, rows in build/piglit-full.csv"
    tail -n 1 build/piglit-full.log; exit $status ;;
  build) configure_and_build build ;;
  asan)
    configure_and_build build-asan -DPIPELENS_SANITIZE=ON
    sanitizer_env
    cd build-asan && exec ctest --output-on-failure -j"$(nproc)" ;;
  fuzz-ci)
    fuzz_build
    cd build-fuzz && exec ctest --output-on-failure -j"$(nproc)" -L fuzz ;;
  fuzz)
    seconds="${1:-600}"
    fuzz_build
    status=0
    for t in "${fuzz_targets[@]}"; do
      name="${t#fuzz_}"
      dict=fuzz/gltf.dict; [ "$name" = lesson ] && dict=fuzz/lesson.dict
      [ "$name" = shader_test ] && dict=fuzz/shader_test.dict
      echo "dev.sh fuzz: $t for $seconds s"
      fuzz/run_fuzzer.sh "build-fuzz/fuzz/$t" "build-fuzz/fuzz/seeds/$name" "$dict" \
          "build-fuzz/fuzz/long/$name" seconds "$seconds" || status=1
    done
    exit $status ;;
  package)
    configure_and_build build
    cd build && cpack -G DEB ;;
  *) echo "dev.sh: unknown step '$what' (run, test, build, asan, fuzz-ci, fuzz [SECONDS], package, piglit or piglit-fetch)"; exit 2 ;;
esac
