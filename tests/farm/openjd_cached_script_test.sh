#!/usr/bin/env bash
# The two-step Open Job Description template of docs/farm.md: its Cache step
# writes the flight cache, its Render step (which depends on it) renders
# chunks from it; the frames equal a one-process render without the cache
# byte for byte. (No OpenJD runtime is packaged for Debian 12; this runs the
# scripts the template embeds, in the order its dependency gives.)
#   openjd_cached_script_test.sh PAPILIO_BINARY SCRATCH_DIR
set -u
papilio=$1 dir=$2
template="$(cd "$(dirname "$0")" && pwd)/../../docs/farm/papilio_render_cached.openjd.yaml"
rm -rf "$dir" && mkdir -p "$dir"
# Step k's embedded file: the lines of its "data: |" block, indentation removed.
embedded() {
  awk -v want="$1" '/^ *data: \|/{n++; on = (n == want); next}
    on && /^            /{sub(/^            /, ""); print; next}
    on && NF{on = 0}' "$template"
}
cache_script=$(embedded 1) render_script=$(embedded 2)
[[ "$cache_script" == *"simulate --quiet --cache"* ]] || { echo "FAIL: step 1 is not the cache"; exit 1; }
[[ "$render_script" == *"render --quiet"*"--cache"* ]] || { echo "FAIL: step 2 does not read it"; exit 1; }
if python3 -c 'import yaml' 2>/dev/null; then
  python3 - "$template" <<'PY' || exit 1
import re, sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
assert doc["specificationVersion"] == "jobtemplate-2023-09", "specificationVersion"
defined = {p["name"] for p in doc["parameterDefinitions"]}
used = set(re.findall(r"\{\{Param\.(\w+)\}\}", open(sys.argv[1]).read()))
assert not used - defined, f"parameters used but not defined: {used - defined}"
cache, render = doc["steps"]
assert cache["name"] == "Cache" and "parameterSpace" not in cache, "Cache: one task"
assert render["dependencies"] == [{"dependsOn": "Cache"}], "Render depends on Cache"
PY
fi
scene="--set simulation.duration_s=2 --set flock.count=6"
look="--size 96x54"
# shellcheck disable=SC2086
"$papilio" render --quiet $scene $look --output "$dir/reference/f_####.png" || exit 1
substitute() {
  local s=$1
  s=${s//'{{Param.Papilio}}'/$papilio}
  s=${s//'{{Param.Cache}}'/$dir/flight.papilio-cache}
  s=${s//'{{Param.Output}}'/$dir/farm/f_####.png}
  s=${s//'{{Param.ChunkSize}}'/31}
  s=${s//'{{Param.LastFrame}}'/120}
  s=${s//'{{Param.SceneArgs}}'/$scene}
  s=${s//'{{Param.RenderArgs}}'/$look}
  printf '%s' "$s"
}
task=$(substitute "$cache_script")
if [[ "$task" == *'{{'* ]]; then echo "FAIL: unsubstituted parameter in: $task"; exit 1; fi
bash -c "$task" || { echo "FAIL: the Cache step failed"; exit 1; }
[[ -s "$dir/flight.papilio-cache" ]] || { echo "FAIL: the Cache step wrote no cache"; exit 1; }
for start in 0 31 62 93; do
  task=$(substitute "${render_script//'{{Task.Param.ChunkStart}}'/$start}")
  if [[ "$task" == *'{{'* ]]; then echo "FAIL: unsubstituted parameter in: $task"; exit 1; fi
  bash -c "$task" > "$dir/task_$start.out" || { echo "FAIL: the Render task for chunk $start failed"; exit 1; }
  grep -q '^openjd_progress: 100.00$' "$dir/task_$start.out" ||
    { echo "FAIL: chunk $start did not report its end"; cat "$dir/task_$start.out"; exit 1; }
done
frames=$(ls "$dir/farm" | wc -l)
if [[ $frames -ne 121 ]]; then echo "FAIL: $frames frames, expected 121"; exit 1; fi
diff -r "$dir/reference" "$dir/farm" >/dev/null || { echo "FAIL: frames from the cache differ from one process"; exit 1; }
echo "openjd cache then render: 4 chunks from one flight cache, 121 frames, byte-identical to one process"
echo "1 passed, 0 failed"
