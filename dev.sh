#!/usr/bin/env bash
# Set-up, build and run in one step, on a fresh Debian 12 machine or this one.
#   ./dev.sh run [ARGS]   the main job: `pipelens ARGS` (the GUI where there is a
#                         display; headless, it renders and inspects and says where)
#   ./dev.sh test         every test (ctest), headless
#   ./dev.sh build        only install what is missing and build
# Installs missing Debian packages with apt-get (as root, or through sudo).
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake pkg-config python3
  libglfw3-dev libglm-dev libimgui-dev libosmesa6-dev libgl-dev libegl-dev
  libtinygltf-dev nlohmann-json3-dev libstb-dev python3-glad fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth imagemagick xdotool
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

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)"

what="${1:-run}"
[ $# -gt 0 ] && shift
case "$what" in
  run) exec ./build/app/pipelens "$@" ;;
  test) cd build && exec ctest --output-on-failure -j"$(nproc)" ;;
  build) ;;
  *) echo "dev.sh: unknown step '$what' (run, test or build)"; exit 2 ;;
esac
