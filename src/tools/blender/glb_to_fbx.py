# Converts papilio's animated .glb to FBX with Blender's own FBX exporter and
# checks the result by importing it again. Run by
# `papilio export --format fbx`:
#
#   blender -b --factory-startup --python-exit-code 1 --python glb_to_fbx.py -- \
#       in.glb out.fbx --fps 60 --frame-start 0 --frame-end 60 --body body --report report.json
#
# Why each step:
# - Debian 12's Blender 3.4 glTF importer calls numpy.bool, which numpy 1.24
#   removed: alias it to bool before the importer loads.
# - The scene's frame rate is set to the export fps before importing, so the
#   glTF key at time k/fps lands on Blender frame k (papilio's frame k).
# - Blender 3.4 imports a glTF animation as the object's action plus an NLA
#   strip; its FBX exporter drops it unless bake_anim_use_nla_strips=False.
#   bake_anim_simplify_factor=0 keeps every key (the default 1.0 thins them).
# - The FBX is Y up, -Z forward in Blender's axis options, i.e. the same
#   world as the glTF: +Y up, +Z the butterfly's forward; 1 unit = 1 m
#   (UnitScaleFactor 100: centimetres per unit, as Maya reads it).
# - The re-import goes into an empty scene; Blender's FBX importer starts the
#   animation at frame 1 whatever the first exported frame was, so the report
#   gives the first and last keyed frames it saw next to the count.
import argparse
import json
import sys
import traceback


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="glb_to_fbx.py")
    p.add_argument("glb")
    p.add_argument("fbx")
    p.add_argument("--fps", type=float, required=True)
    p.add_argument("--frame-start", type=int, required=True)
    p.add_argument("--frame-end", type=int, required=True)
    p.add_argument("--body", default="body")
    p.add_argument("--report", required=True)
    return p.parse_args(argv)


def alias_numpy_bool():
    import numpy
    if "bool" not in numpy.__dict__:
        numpy.bool = bool


def set_fps(scene, fps):
    # Blender keeps fps as an integer over a float base: 29.97 = 30 / 1.001.
    whole = max(1, round(fps))
    scene.render.fps = whole
    scene.render.fps_base = whole / fps


def key_frames(obj):
    """Sorted frames of the keys on obj's location/rotation curves, and their count per curve."""
    ad = obj.animation_data
    actions = []
    if ad is not None:
        if ad.action is not None:
            actions.append(ad.action)
        for track in ad.nla_tracks:
            for strip in track.strips:
                if strip.action is not None and strip.action not in actions:
                    actions.append(strip.action)
    counts, frames = {}, set()
    for action in actions:
        for fc in action.fcurves:
            if fc.data_path.startswith(("location", "rotation")):
                counts[f"{action.name}:{fc.data_path}[{fc.array_index}]"] = len(fc.keyframe_points)
                frames.update(round(k.co[0], 4) for k in fc.keyframe_points)
    return counts, sorted(frames)


def main():
    args = parse_args()
    alias_numpy_bool()
    import bpy

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    set_fps(scene, args.fps)
    bpy.ops.import_scene.gltf(filepath=args.glb)
    scene.frame_start = args.frame_start
    scene.frame_end = args.frame_end
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if cameras:
        scene.camera = cameras[0]
    bpy.ops.export_scene.fbx(
        filepath=args.fbx,
        object_types={"EMPTY", "MESH", "CAMERA"},
        axis_forward="-Z",
        axis_up="Y",
        apply_unit_scale=True,
        add_leaf_bones=False,
        bake_anim=True,
        bake_anim_use_all_bones=True,
        bake_anim_use_nla_strips=False,
        bake_anim_use_all_actions=False,
        bake_anim_force_startend_keying=True,
        bake_anim_step=1.0,
        bake_anim_simplify_factor=0.0,
        path_mode="COPY",
        embed_textures=True,
    )

    # Check by reading it back.
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    set_fps(scene, args.fps)
    bpy.ops.import_scene.fbx(filepath=args.fbx)
    body = bpy.data.objects.get(args.body)
    expected = args.frame_end - args.frame_start + 1
    report = {"frames_expected": expected, "objects": sorted(o.name for o in bpy.data.objects)}
    if body is None:
        report.update(ok=False, body_keys=0, error=f"no object '{args.body}' after re-import")
    else:
        counts, frames = key_frames(body)
        per_curve = sorted(set(counts.values()))
        report.update(
            body_curves=counts,
            body_keys=min(per_curve) if per_curve else 0,
            first_key_frame=frames[0] if frames else None,
            last_key_frame=frames[-1] if frames else None,
            ok=bool(per_curve) and per_curve == [expected],
        )
    camera = next((o for o in bpy.data.objects if o.type == "CAMERA"), None)
    if camera is not None:
        report["camera"] = camera.name
        report["camera_keys"] = min(key_frames(camera)[0].values(), default=0)
    with open(args.report, "w") as f:
        json.dump(report, f, indent=1)
    print("glb_to_fbx:", json.dumps({k: report[k] for k in ("ok", "body_keys", "frames_expected")}))
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    try:
        code = main()
    except Exception:
        traceback.print_exc()
        code = 1
    sys.exit(code)
