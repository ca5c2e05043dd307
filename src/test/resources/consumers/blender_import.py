# Imports a TRePS mesh into an empty Blender scene and prints one JSON line: the object's dimensions,
# its bounding box, triangle count, and the images its material uses (with their pixel sizes).
# usage: blender -b --factory-startup --python-exit-code 1 --python blender_import.py -- FILE [RENDER.png]
import bpy, json, sys
from mathutils import Vector

try:
    # Debian's Blender 3.4 glTF importer still says np.bool, which numpy 1.24 (Debian 12) removed
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
except ImportError:
    pass

args = sys.argv[sys.argv.index("--") + 1:]
path = args[0]
bpy.ops.wm.read_factory_settings(use_empty=True)
if path.endswith(".stl"):
    bpy.ops.import_mesh.stl(filepath=path)
elif path.endswith(".obj"):
    # TRePS writes Z up; tell the importer so it leaves the axes alone
    bpy.ops.wm.obj_import(filepath=path, forward_axis='Y', up_axis='Z')
else:
    bpy.ops.import_scene.gltf(filepath=path)
objects = [o for o in bpy.context.scene.objects if o.type == 'MESH']
o = objects[0]
corners = [o.matrix_world @ Vector(c) for c in o.bound_box]
images = []
for slot in o.material_slots:
    if slot.material and slot.material.use_nodes:
        for n in slot.material.node_tree.nodes:
            if n.type == 'TEX_IMAGE' and n.image:
                links = [l.to_node.type + "." + l.to_socket.name for l in n.outputs[0].links]
                images.append({"name": n.image.name, "size": list(n.image.size), "to": links})
o.data.calc_loop_triangles()
print("TREPS " + json.dumps({
    "objects": len(objects),
    "dimensions": list(o.dimensions),
    "min": [min(c[i] for c in corners) for i in range(3)],
    "max": [max(c[i] for c in corners) for i in range(3)],
    "triangles": len(o.data.loop_triangles),
    "images": images,
}))
if len(args) > 1:
    # a picture for docs/exports.md: the imported canvas under a low sun, seen from the front and above
    scene = bpy.context.scene
    size = max(o.dimensions)
    centre = sum(corners, Vector()) / 8
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.location = centre + Vector((0.15 * size, -0.95 * size, 0.75 * size))
    cam.rotation_euler = (centre - cam.location).to_track_quat('-Z', 'Y').to_euler()
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", 'SUN'))
    sun.data.energy = 4
    sun.rotation_euler = (1.1, 0.0, 0.6)
    scene.collection.objects.link(sun)
    scene.camera = cam
    scene.world = bpy.data.worlds.new("world")
    scene.world.color = (0.05, 0.05, 0.06)
    scene.render.engine = 'CYCLES'
    scene.cycles.samples = 24
    scene.cycles.device = 'CPU'
    scene.render.resolution_x, scene.render.resolution_y = 960, 600
    scene.render.filepath = args[1]
    bpy.ops.render.render(write_still=True)
