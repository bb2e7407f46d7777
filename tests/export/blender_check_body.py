# Blender-side check of papilio's exports, run by blender_export_test:
#
#   blender -b --factory-startup --python-exit-code 1 --python blender_check_body.py -- \
#       FILE(.glb|.fbx) EXPECTED.json
#
# EXPECTED.json: {"fps": 60, "frame_offset": 0, "body": "body", "tolerance_m": 1e-5,
#                 "frames": {"0": [x, y, z], ...}}  (papilio world axes, metres)
# Imports FILE into an empty scene at that fps, and for each papilio frame k
# compares the body's world position at Blender frame k + frame_offset with
# the expected one. Blender is Z up: papilio (x, y, z) = Blender (x, z, -y).
# Prints one line per frame and a JSON summary; exits 1 on any mismatch.
import json
import sys

args = sys.argv[sys.argv.index("--") + 1:]
path, expected_path = args[0], args[1]
with open(expected_path) as f:
    expected = json.load(f)

import numpy  # Debian 12's Blender 3.4 glTF importer calls numpy.bool (removed in numpy 1.24)
if "bool" not in numpy.__dict__:
    numpy.bool = bool
import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
fps = float(expected["fps"])
scene.render.fps = max(1, round(fps))
scene.render.fps_base = scene.render.fps / fps
if path.lower().endswith(".fbx"):
    bpy.ops.import_scene.fbx(filepath=path)
else:
    bpy.ops.import_scene.gltf(filepath=path)
body = bpy.data.objects[expected.get("body", "body")]
offset = int(expected.get("frame_offset", 0))
tolerance = float(expected.get("tolerance_m", 1e-5))
worst = 0.0
rows = []
for key, want in sorted(expected["frames"].items(), key=lambda kv: int(kv[0])):
    frame = int(key)
    scene.frame_set(frame + offset)
    t = body.matrix_world.translation
    got = [t.x, t.z, -t.y]
    err = max(abs(g - w) for g, w in zip(got, want))
    worst = max(worst, err)
    rows.append({"frame": frame, "blender_frame": frame + offset, "got": got, "want": want, "error_m": err})
    print(f"check_body: papilio frame {frame:4d} (Blender frame {frame + offset:4d}): "
          f"Blender ({got[0]: .6f}, {got[1]: .6f}, {got[2]: .6f}) m, Track ({want[0]: .6f}, {want[1]: .6f}, "
          f"{want[2]: .6f}) m, |error| {err:.2e} m")
ok = worst <= tolerance
print("check_body:", json.dumps({"file": path, "frames_checked": len(rows), "worst_error_m": worst,
                                 "tolerance_m": tolerance, "ok": ok}))
sys.exit(0 if ok else 1)
