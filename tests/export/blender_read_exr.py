# Blender's EXR reader on a papilio frame: the compositor's Image node lists
# the file's passes, and each pass named on the command line is written out
# through the Composite node (as a float EXR) for the test to compare.
#   blender -b --factory-startup --python-exit-code 1 --python THIS -- IN.exr W H OUT_DIR PASS...
import bpy, sys, json, os
args = sys.argv[sys.argv.index("--") + 1:]
path, width, height, out_dir, passes = args[0], int(args[1]), int(args[2]), args[3], args[4:]
img = bpy.data.images.load(path)
scene = bpy.context.scene
scene.use_nodes = True
tree = scene.node_tree
for n in list(tree.nodes):
    tree.nodes.remove(n)
node = tree.nodes.new("CompositorNodeImage")
node.image = img
print("SOCKETS " + json.dumps([o.name for o in node.outputs if o.enabled]))
cam = bpy.data.objects.new("cam", bpy.data.cameras.new("cam"))
scene.collection.objects.link(cam)
scene.camera = cam
for layer in scene.view_layers:
    layer.use = True
comp = tree.nodes.new("CompositorNodeComposite")
comp.use_alpha = True
s = scene.render
s.resolution_x, s.resolution_y, s.resolution_percentage = width, height, 100
s.use_compositing = True
s.use_sequencer = False
s.image_settings.file_format = "OPEN_EXR"
s.image_settings.color_depth = "32"
s.image_settings.color_mode = "RGBA"
for p in passes:
    tree.links.new(node.outputs[p], comp.inputs[0])
    s.filepath = os.path.join(out_dir, p + ".exr")
    bpy.ops.render.render(write_still=True)
