# An animator's guide, made in Blender as issue 9 describes: an empty named
# "Guide", its location keyed at four frames (Blender's default Bezier easing,
# so it starts and ends at rest), exported as GLB with animation.
#   blender -b --factory-startup --python-exit-code 1 --python THIS -- OUT.glb
import bpy, sys
argv = sys.argv[sys.argv.index("--") + 1:]
out = argv[0]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 24
scene.frame_start = 0
scene.frame_end = 144
guide = bpy.data.objects.new("Guide", None)
scene.collection.objects.link(guide)
# papilio's axes: x left, y up, z forward; Blender's glTF export maps Blender (X, Y, Z) to glTF (X, Z, -Y).
keys = [(0, (0, 0, 0)), (48, (0, 0.3, 3)), (96, (1.5, 0.3, 5.0)), (144, (3.5, 0.3, 5.5))]
for frame, (x, y, z) in keys:
    guide.location = (x, -z, y)
    guide.keyframe_insert(data_path="location", frame=frame)
bpy.ops.export_scene.gltf(filepath=out, export_format='GLB', export_animations=True)
print("wrote", out)
