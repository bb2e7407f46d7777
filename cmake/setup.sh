#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine (run as root or with sudo).
#   bash cmake/setup.sh render   install what is missing, build, render the default clip
#   bash cmake/setup.sh test     install what is missing, build, run the whole test suite
# BUILD_DIR (default: build) picks the build folder.
set -euo pipefail

mode="${1:-}"
if [[ "$mode" != render && "$mode" != test ]]; then
  echo "usage: bash cmake/setup.sh render|test" >&2
  exit 2
fi
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"

# Build tools and libraries, all from Debian 12's archive.
packages=(
  g++ cmake make git pkg-config ca-certificates python3
  libosmesa6-dev libegl-dev libegl1-mesa-dev libgbm-dev
  python3-glad libglm-dev libassimp-dev libstb-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libdeflate-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # export: FBX through Blender (its glTF importer needs numpy), the glTF validator on node
  blender python3-numpy nodejs
)
# npm ships inside some nodejs builds (NodeSource); Debian's own is a separate package.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  as_root=()
  if [[ $(id -u) -ne 0 ]]; then
    if command -v sudo >/dev/null; then as_root=(sudo); else
      echo "papilio setup: missing packages (${missing[*]}) and not root; run as root or install sudo" >&2
      exit 1
    fi
  fi
  echo "papilio setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  if ! "${as_root[@]}" apt-get update -qq || \
     ! "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
    echo "papilio setup: apt-get could not install: ${missing[*]}" >&2
    echo "  (is this Debian 12 with its package archive reachable?)" >&2
    exit 1
  fi
fi

werror=OFF
[[ "${CI:-}" == true || "$mode" == test ]] && werror=ON
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPAPILIO_WERROR="$werror" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"

if [[ "$mode" == render ]]; then
  # The paper's flight, 20 s at 60 fps, into renders/default/frame_####.png.
  "$build_dir/papilio" render
else
  # The Khronos glTF validator for the export tests, into the build folder.
  if [[ ! -f "$build_dir/npm/node_modules/gltf-validator/package.json" ]]; then
    if ! npm install --prefix "$build_dir/npm" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10; then
      echo "papilio setup: npm could not install gltf-validator (is the npm registry reachable?)" >&2
      exit 1
    fi
  fi
  ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
fi
