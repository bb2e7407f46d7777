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
source cmake/find_npm.sh

# Build tools and libraries, all from Debian 12's archive.
packages=(
  g++ cmake make git pkg-config ca-certificates python3
  # assimp's CMake config links libz.so, which only zlib1g-dev provides
  zlib1g-dev
  libosmesa6-dev libegl-dev libegl1-mesa-dev libgbm-dev
  python3-glad libglm-dev libassimp-dev libstb-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libdeflate-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # export: FBX through Blender (its glTF importer needs numpy), the glTF validator on node
  blender python3-numpy nodejs
  # farm tests: GNU parallel runs render chunks at once; a single-node Slurm cluster
  parallel slurm-wlm munge
)
# npm ships inside some nodejs builds (NodeSource); Debian's own is a separate
# package that conflicts with those, so it is added only where it fits.
if ! find_npm >/dev/null; then
  if debian_npm_fits; then
    packages+=(npm)
  else
    echo "papilio setup: node is installed ($(command -v node || echo 'package nodejs'), not Debian's) without npm," >&2
    echo "  and Debian's npm package would replace that nodejs. Either install the npm that goes with it" >&2
    echo "  (NodeSource's nodejs package bundles it), or remove it (apt-get remove nodejs) and rerun:" >&2
    echo "  this set-up then installs Debian's nodejs and npm." >&2
    exit 1
  fi
fi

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

# Both modes configure the same build, so switching between them rebuilds
# nothing. Warnings are errors in both: the set-up targets Debian 12's GCC,
# on which CI keeps the tree warning-free.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPAPILIO_WERROR=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc)"

if [[ "$mode" == render ]]; then
  # The paper's flight, 20 s at 60 fps, into renders/default/frame_####.png.
  "$build_dir/papilio" render
else
  # The Khronos glTF validator for the export tests, into the build folder.
  if [[ ! -f "$build_dir/npm/node_modules/gltf-validator/package.json" ]]; then
    read -r -a npm_command <<<"$(find_npm)"
    if ! "${npm_command[@]}" install --prefix "$build_dir/npm" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10; then
      echo "papilio setup: npm could not install gltf-validator (is the npm registry reachable?)" >&2
      exit 1
    fi
  fi
  ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
fi
