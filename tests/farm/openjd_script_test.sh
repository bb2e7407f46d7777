#!/usr/bin/env bash
# The Open Job Description template of docs/farm.md: its task script, with the
# template's parameters substituted as a worker would, renders chunks that
# equal a one-process render byte for byte. (No OpenJD runtime is packaged
# for Debian 12; this runs the script the template embeds.)
#   openjd_script_test.sh PAPILIO_BINARY SCRATCH_DIR
set -u
papilio=$1 dir=$2
template="$(cd "$(dirname "$0")" && pwd)/../../docs/farm/papilio_render.openjd.yaml"
rm -rf "$dir" && mkdir -p "$dir"
# The embedded file: the lines after "data: |", indentation removed.
script=$(awk '/^ *data: \|/{on=1; next} on{sub(/^            /, ""); print}' "$template")
[[ -n "$script" ]] || { echo "FAIL: no embedded script in $template"; exit 1; }
# Where PyYAML is at hand: the template parses, and every parameter it uses is defined.
if python3 -c 'import yaml' 2>/dev/null; then
  python3 - "$template" <<'PY' || exit 1
import re, sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
assert doc["specificationVersion"] == "jobtemplate-2023-09", "specificationVersion"
defined = {p["name"] for p in doc["parameterDefinitions"]}
used = set(re.findall(r"\{\{Param\.(\w+)\}\}", open(sys.argv[1]).read()))
missing = used - defined
assert not missing, f"parameters used but not defined: {missing}"
step = doc["steps"][0]
assert step["parameterSpace"]["taskParameterDefinitions"][0]["type"] == "INT"
PY
fi
args="--size 96x54 --set simulation.duration_s=2"
# shellcheck disable=SC2086
"$papilio" render --quiet $args --output "$dir/reference/f_####.png" || exit 1
for start in 0 31 62 93; do  # ChunkStarts 0-120:31
  task=${script//'{{Task.Param.ChunkStart}}'/$start}
  task=${task//'{{Param.ChunkSize}}'/31}
  task=${task//'{{Param.LastFrame}}'/120}
  task=${task//'{{Param.Papilio}}'/$papilio}
  task=${task//'{{Param.Output}}'/$dir/farm/f_####.png}
  task=${task//'{{Param.RenderArgs}}'/$args}
  if [[ "$task" == *'{{'* ]]; then echo "FAIL: unsubstituted parameter in: $task"; exit 1; fi
  bash -c "$task" > "$dir/task_$start.out" || { echo "FAIL: the task for chunk $start failed"; exit 1; }
  # What the runtime reads: status lines, then the percent, ending whole.
  want=31; ((start == 93)) && want=28  # 93-120
  grep -q "^openjd_status: rendering $want frames\$" "$dir/task_$start.out" ||
    { echo "FAIL: chunk $start printed no openjd_status"; cat "$dir/task_$start.out"; exit 1; }
  last=$(grep '^openjd_progress: ' "$dir/task_$start.out" | tail -n 1)
  n=$(grep -c '^openjd_progress: ' "$dir/task_$start.out")
  if [[ "$last" != "openjd_progress: 100.00" || $n -ne $((want + 1)) ]]; then
    echo "FAIL: chunk $start: $n progress lines ending '$last'"; exit 1
  fi
  if grep -v -q '^openjd_' "$dir/task_$start.out"; then
    echo "FAIL: chunk $start printed more than OpenJD lines on stdout"; exit 1
  fi
done
frames=$(ls "$dir/farm" | wc -l)
if [[ $frames -ne 121 ]]; then echo "FAIL: $frames frames, expected 121"; exit 1; fi
diff -r "$dir/reference" "$dir/farm" >/dev/null || { echo "FAIL: chunks differ from one process"; exit 1; }
echo "openjd task script: 4 chunks, 121 frames, byte-identical to one process, openjd_progress to 100"
echo "1 passed, 0 failed"
