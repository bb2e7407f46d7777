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
  # video out (H.264, VP9, ProRes through FFmpeg's libraries) and EXR out (OpenEXR 3)
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libopenexr-dev
  # readers in the tests: ffprobe and exrheader beside our own libav/OpenEXR reads
  ffmpeg openexr
  # export: FBX through Blender (its glTF importer needs numpy), the glTF validator on node
  blender python3-numpy nodejs
  # farm tests: GNU parallel runs render chunks at once; a single-node Slurm cluster
  parallel slurm-wlm munge
  # fuzzing: clang's libFuzzer (its runtime is in libclang-rt); the layout check: clang-format
  clang libclang-rt-14-dev clang-format
  # --plot figures: gnuplot, driven as a program (io/plot/gnuplot_writer.h)
  gnuplot-nox
  # the set's geometry queries: Embree 3's closest points and rays (src/world/)
  libembree-dev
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

if [[ "$mode" == render ]]; then
  # Only the program: a first clip does not wait for the test suite to compile.
  cmake --build "$build_dir" -j"$(nproc)" --target papilio
  # The paper's flight, 20 s at 60 fps, into renders/default/frame_####.png.
  "$build_dir/papilio" render
else
  # The layout first, before minutes of building: every C++ file of src/ and
  # tests/ as .clang-format has it (clang-format -i FILE mends one).
  mapfile -t sources < <(git ls-files 'src/*.cpp' 'src/*.h' 'tests/*.cpp' 'tests/*.h' 2>/dev/null ||
                         find src tests -name '*.cpp' -o -name '*.h')
  if ! clang-format --dry-run --Werror "${sources[@]}"; then
    echo "papilio setup: these files are not formatted as .clang-format says; run clang-format -i on them" >&2
    exit 1
  fi
  echo "papilio setup: ${#sources[@]} C++ files formatted as .clang-format says" >&2
  # Each step's start in seconds since this script began, for docs/testing.md's timings.
  step() { echo "papilio setup: [${SECONDS} s] $*" >&2; }
  step "the release build ($build_dir)"
  cmake --build "$build_dir" -j"$(nproc)"
  # The Khronos glTF validator for the export tests, into the build folder.
  if [[ ! -f "$build_dir/npm/node_modules/gltf-validator/package.json" ]]; then
    read -r -a npm_command <<<"$(find_npm)"
    if ! "${npm_command[@]}" install --prefix "$build_dir/npm" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10; then
      echo "papilio setup: npm could not install gltf-validator (is the npm registry reachable?)" >&2
      exit 1
    fi
  fi
  step "the release suite"
  ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"

  # The same suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its
  # own build folder. The only suppression is Mesa's own context leak. -O1
  # -g1 (ASan's advice, and line tables for its reports) builds in about 60 %
  # of -O2 -g's time: the instrumented -O2 build was half of CI.
  asan_dir="${build_dir}-asan"
  cmake -S . -B "$asan_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPAPILIO_SANITIZE=ON \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DPAPILIO_WERROR=ON -DPAPILIO_BUILD_BENCHMARKS=OFF >/dev/null
  step "the ASan + UBSan build ($asan_dir)"
  cmake --build "$asan_dir" -j"$(nproc)"
  ln -sfn "$(realpath "$build_dir/npm")" "$asan_dir/npm"  # the validator, installed once
  step "the test suite under ASan + UBSan"
  LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan_dir" --output-on-failure -j"$(nproc)"

  # Fuzzing: each libFuzzer target (clang, with ASan + UBSan, built at -O1
  # -g1 as the sanitizer build is) from the committed corpus, about 10 s each. A fixed seed and run count make the
  # run repeatable (CI cannot fail by chance); PAPILIO_FUZZ_SECONDS=N explores
  # for N s per target with fresh randomness instead. A finding fails the run
  # and is kept in $fuzz_dir/findings, to be added to tests/fuzz/corpus with
  # its fix (the replay tests then keep it fixed).
  fuzz_dir="${build_dir}-fuzz"
  fuzz_plan=("scene_file 25000" "set_override 10000" "frame_list 500000" "frame_pattern 800000"
             "model_import 8000" "guide_csv 300000" "control_file 300000")
  CC=clang CXX=clang++ cmake -S . -B "$fuzz_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPAPILIO_FUZZ=ON \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DPAPILIO_SANITIZE=ON -DPAPILIO_BUILD_BENCHMARKS=OFF >/dev/null
  step "the fuzz build ($fuzz_dir)"
  fuzz_targets=()
  for entry in "${fuzz_plan[@]}"; do fuzz_targets+=("papilio_fuzz_${entry%% *}"); done
  cmake --build "$fuzz_dir" -j"$(nproc)" --target "${fuzz_targets[@]}"
  rm -rf "$fuzz_dir/corpus" "$fuzz_dir/findings"
  mkdir -p "$fuzz_dir/findings"
  step "fuzzing ${#fuzz_plan[@]} targets"
  for entry in "${fuzz_plan[@]}"; do
    target=${entry%% *} runs=${entry##* }
    budget=(-seed=1 -runs="$runs")
    [[ -n "${PAPILIO_FUZZ_SECONDS:-}" ]] && budget=(-max_total_time="$PAPILIO_FUZZ_SECONDS")
    mkdir -p "$fuzz_dir/corpus/$target"
    if ! "$fuzz_dir/tests/fuzz/papilio_fuzz_$target" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$fuzz_dir/findings/$target-" \
        "$fuzz_dir/corpus/$target" "tests/fuzz/corpus/$target" 2>"$fuzz_dir/$target.log"; then
      tail -n 40 "$fuzz_dir/$target.log" >&2
      echo "papilio setup: fuzzing $target found a failure; its input is in $fuzz_dir/findings" >&2
      exit 1
    fi
    echo "papilio setup: fuzzed $target: $(grep -E '^stat::number_of_executed_units' "$fuzz_dir/$target.log" | grep -oE '[0-9]+$') inputs, nothing found" >&2
  done
  echo "fuzz: ${#fuzz_plan[@]} passed, 0 failed"
  step "done"
fi
