"""Ground truth for `treps capture` tests: photos of a known relief under 24 known sun lights, rendered by Cycles.

Run by Debian's blender (docs/capture.md, "How the tests know the truth"):
    blender -b --factory-startup --python-exit-code 1 --python scripts/capture/render_truth.py -- OUT_DIR [SIZE] [SAMPLES]

Writes under OUT_DIR:
    diffuse/NN.png     8-bit sRGB: a displaced plane with a Lambertian paint (colour varies over the canvas), glossy black sphere in frame
    varnished/NN.png   the same relief under a glossy clear coat
    diffuse/lights.lp, varnished/lights.lp   the true light directions (camera frame: x right, y up, z to the camera)
    truth_normal.png   16-bit RGB, (n+1)/2, y up: the relief's analytic normals at the pixel centres
    truth_height.png   16-bit gray, height normalised to 0..1 over the relief depth
    truth.txt          depth and pixel size in scene units, the sphere's centre and radius in pixels

The camera is orthographic and looks down -Z, so the scene's frame is the camera frame of an LP file. The sphere casts
no shadow (visible_shadow off): the tests measure the fit on the relief's own shadows and highlights, not the sphere's.
"""
import math
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
OUT = os.path.abspath(argv[0] if argv else "target/capture-truth")
SIZE = int(argv[1]) if len(argv) > 1 else 256
SAMPLES = int(argv[2]) if len(argv) > 2 else 64
GRID = 2 * SIZE            # mesh vertices a side: two a pixel, so smooth shading follows the analytic normals closely
HALF = 1.0                 # the canvas spans -1..1 in x and y, filling the frame
SPHERE = (0.62, 0.62, 0.3)  # centre x, y and radius (scene units); it rests on the canvas


def height(x, y):
    """Bumps, a ridge and a ripple, like dabs and drags of thick paint; flat under the sphere. Smooth everywhere."""
    h = np.zeros_like(x)
    for cx, cy, a, s in [(-0.45, -0.35, 0.09, 0.16), (0.1, -0.5, 0.07, 0.10), (-0.5, 0.45, 0.08, 0.13),
                         (0.35, 0.05, 0.06, 0.09), (-0.05, 0.2, 0.05, 0.07), (0.6, -0.3, 0.07, 0.12)]:
        h += a * np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * s * s))
    # a ridge along a slanted line (a drag of the knife), fading out smoothly above y = 0.3
    d = x + 0.3 * y - 0.1
    h += 0.04 * np.exp(-d * d / (2 * 0.05 ** 2)) / (1 + np.exp((y - 0.3) / 0.06))
    h += 0.012 * np.sin(9 * x) * np.exp(-((y + 0.7) / 0.25) ** 2)
    return h


def relief(x, y):
    """Height and its gradient (central differences of the smooth height: exact to ~1e-8)."""
    e = 1e-5
    return height(x, y), (height(x + e, y) - height(x - e, y)) / (2 * e), (height(x, y + e) - height(x, y - e)) / (2 * e)


def lights():
    """24 directions towards the lights: six elevations 15..65 degrees, four azimuths each, turned ring by ring."""
    out = []
    for ring, elev in enumerate([15, 25, 35, 45, 55, 65]):
        for k in range(4):
            az = math.radians(90 * k + 37 * ring + 10)
            e = math.radians(elev)
            out.append((math.cos(e) * math.cos(az), math.cos(e) * math.sin(az), math.sin(e)))
    return out


def clear():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def canvas_mesh():
    n = GRID
    xs = np.linspace(-HALF, HALF, n + 1)
    X, Y = np.meshgrid(xs, xs)
    H, _, _ = relief(X, Y)
    verts = np.stack([X.ravel(), Y.ravel(), H.ravel()], axis=1)
    idx = np.arange((n + 1) * (n + 1)).reshape(n + 1, n + 1)
    faces = np.stack([idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()], axis=1)
    me = bpy.data.meshes.new("canvas")
    me.from_pydata(verts.tolist(), [], faces.tolist())
    me.update()
    for p in me.polygons:
        p.use_smooth = True
    ob = bpy.data.objects.new("canvas", me)
    bpy.context.scene.collection.objects.link(ob)
    return ob


def paint_material(varnished):
    m = bpy.data.materials.new("paint")
    m.use_nodes = True
    nt = m.node_tree
    for node in list(nt.nodes):
        nt.nodes.remove(node)
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    # colour over the canvas from the object's coordinates: each channel its own gradient, so albedo is per channel
    tex = nt.nodes.new("ShaderNodeTexCoord")
    sep = nt.nodes.new("ShaderNodeSeparateXYZ")
    nt.links.new(tex.outputs["Object"], sep.inputs[0])
    def lerp_channel(inp, lo, hi):
        mr = nt.nodes.new("ShaderNodeMapRange")
        mr.inputs["From Min"].default_value = -1.0; mr.inputs["From Max"].default_value = 1.0
        mr.inputs["To Min"].default_value = lo; mr.inputs["To Max"].default_value = hi
        nt.links.new(inp, mr.inputs["Value"])
        return mr.outputs["Result"]
    comb = nt.nodes.new("ShaderNodeCombineRGB")
    nt.links.new(lerp_channel(sep.outputs["X"], 0.25, 0.75), comb.inputs["R"])
    nt.links.new(lerp_channel(sep.outputs["Y"], 0.30, 0.65), comb.inputs["G"])
    nt.links.new(lerp_channel(sep.outputs["X"], 0.60, 0.20), comb.inputs["B"])
    if varnished:
        bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
        bsdf.inputs["Roughness"].default_value = 1.0
        bsdf.inputs["Specular"].default_value = 0.0
        bsdf.inputs["Clearcoat"].default_value = 1.0
        bsdf.inputs["Clearcoat Roughness"].default_value = 0.12
        nt.links.new(comb.outputs[0], bsdf.inputs["Base Color"])
        nt.links.new(bsdf.outputs[0], out.inputs["Surface"])
    else:
        bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
        bsdf.inputs["Roughness"].default_value = 0.0
        nt.links.new(comb.outputs[0], bsdf.inputs["Color"])
        nt.links.new(bsdf.outputs[0], out.inputs["Surface"])
    return m


def sphere():
    bpy.ops.mesh.primitive_uv_sphere_add(segments=96, ring_count=48, radius=SPHERE[2],
                                         location=(SPHERE[0], SPHERE[1], SPHERE[2]))
    ob = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    m = bpy.data.materials.new("black-glossy")
    m.use_nodes = True
    b = m.node_tree.nodes["Principled BSDF"]
    b.inputs["Base Color"].default_value = (0.01, 0.01, 0.01, 1)
    b.inputs["Roughness"].default_value = 0.04
    b.inputs["Specular"].default_value = 1.0
    ob.data.materials.append(m)
    ob.visible_shadow = False
    return ob


def scene(varnished):
    clear()
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    sc.cycles.device = "CPU"
    sc.cycles.samples = SAMPLES
    sc.cycles.use_denoising = False
    sc.cycles.max_bounces = 4
    sc.cycles.seed = 1
    sc.render.resolution_x = SIZE
    sc.render.resolution_y = SIZE
    sc.render.resolution_percentage = 100
    sc.render.image_settings.file_format = "PNG"
    sc.render.image_settings.color_mode = "RGB"
    sc.render.image_settings.color_depth = "8"
    sc.view_settings.view_transform = "Standard"
    sc.view_settings.look = "None"
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    sc.world = world
    cam_data = bpy.data.cameras.new("cam")
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = 2 * HALF
    cam = bpy.data.objects.new("cam", cam_data)
    cam.location = (0, 0, 5)
    sc.collection.objects.link(cam)
    sc.camera = cam
    ob = canvas_mesh()
    ob.data.materials.append(paint_material(varnished))
    sphere()
    sun_data = bpy.data.lights.new("sun", "SUN")
    sun_data.energy = 2.6
    sun_data.angle = math.radians(1.0)
    sun = bpy.data.objects.new("sun", sun_data)
    sc.collection.objects.link(sun)
    return sc, sun


def render_set(name, varnished):
    sc, sun = scene(varnished)
    folder = os.path.join(OUT, name)
    os.makedirs(folder, exist_ok=True)
    lines = []
    for i, l in enumerate(lights()):
        sun.rotation_mode = "QUATERNION"
        sun.rotation_quaternion = Vector(l).to_track_quat("Z", "Y")
        file = "%02d.png" % i
        sc.render.filepath = os.path.join(folder, file)
        bpy.ops.render.render(write_still=True)
        lines.append("%s %.6f %.6f %.6f" % (file, l[0], l[1], l[2]))
    with open(os.path.join(folder, "lights.lp"), "w") as f:
        f.write("%d\n" % len(lines) + "\n".join(lines) + "\n")


def save_png16(path, rgb, channels):
    """rgb: rows top-down, values 0..1. Written through Blender's image writer as data (no colour transform)."""
    h, w = rgb.shape[:2]
    img = bpy.data.images.new("out", w, h, alpha=True, float_buffer=True)
    img.colorspace_settings.name = "Non-Color"
    px = np.ones((h, w, 4), dtype=np.float32)
    px[:, :, :3] = rgb if rgb.ndim == 3 else rgb[:, :, None]
    img.pixels.foreach_set(px[::-1].ravel())   # Blender's rows go bottom-up
    img.filepath_raw = path
    img.file_format = "PNG"
    sc = bpy.context.scene
    sc.render.image_settings.file_format = "PNG"
    sc.render.image_settings.color_mode = "RGB" if channels == 3 else "BW"
    sc.render.image_settings.color_depth = "16"
    img.save_render(path, scene=sc)


def truth():
    px = 2 * HALF / SIZE
    c = -HALF + (np.arange(SIZE) + 0.5) * px
    X, Y = np.meshgrid(c, -c)        # rows top-down: image y grows downwards, scene y upwards
    H, HX, HY = relief(X, Y)
    n = np.stack([-HX, -HY, np.ones_like(H)], axis=2)
    n /= np.linalg.norm(n, axis=2, keepdims=True)
    save_png16(os.path.join(OUT, "truth_normal.png"), (n + 1) / 2, 3)
    lo, hi = H.min(), H.max()
    save_png16(os.path.join(OUT, "truth_height.png"), (H - lo) / (hi - lo), 1)
    cx = (SPHERE[0] + HALF) / px
    cy = (HALF - SPHERE[1]) / px
    with open(os.path.join(OUT, "truth.txt"), "w") as f:
        f.write("depth %.6f\npixel %.6f\nsphere %.3f %.3f %.3f\n" % (hi - lo, px, cx, cy, SPHERE[2] / px))


os.makedirs(OUT, exist_ok=True)
render_set("diffuse", False)
render_set("varnished", True)
clear()
truth()
