"""Renders the room-light test frames with Blender Cycles (headless, seeded).

    blender -b --factory-startup --python-exit-code 1 --python make_room.py -- OUT_DIR [--only NAME]

The scene is built in the kiosk's screen frame (docs/room-light.md): x to the right as a visitor facing the
painting sees it, y up, z from the painting into the room. The camera sits at the painting's centre (the
origin) and looks into the room (+z) with its up along +y, so the image's right is the screen's -x.

Cycles renders linear radiance. The frames are written the way a webcam delivers them: first the lens's veiling
glare (every real lens scatters a few per cent of the light into a wide halo: modelled as 97% of the image plus
3% of it blurred by a Gaussian about 6 px wide, in linear light), then the "Standard" view transform (the sRGB
transfer curve, no filmic tone mapping, exposure 0), clipped to 0..1 and quantised to 8 bits with no dither. Every
lamp core saturates to 255 (the lamps are 10 to 30 times full scale); its colour survives only in the halo.
lamps.csv lists every lamp (position, linear Rec.709 colour, emission strength, radius); frames.csv which lamps
are on and where the visitor stands in each frame.
"""
import math
import os
import sys

import bpy

W, H, FOV_DEG = 320, 240, 60.0
SAMPLES = 24
# name, position (screen frame, m), linear Rec.709 colour, emission strength, sphere radius (m)
LAMPS = [
    ("warm", (1.2, 0.8, 4.0), (1.0, 0.62, 0.32), 30.0, 0.15),    # image left, upper: the strongest
    ("daylight", (-1.5, 1.0, 5.0), (0.70, 0.85, 1.0), 15.0, 0.10),
    ("green", (-0.5, -0.3, 3.5), (0.75, 1.0, 0.55), 12.0, 0.08),
]
# frame name, lamps on, visitor x (None: nobody), noise seed
FRAMES = [
    ("all_on_0", ("warm", "daylight", "green"), None, 1),
    ("all_on_1", ("warm", "daylight", "green"), None, 2),
    ("all_on_2", ("warm", "daylight", "green"), None, 3),
    ("warm_off_0", ("daylight", "green"), None, 4),
    ("warm_off_1", ("daylight", "green"), None, 5),
]
# a visitor (a dark figure 0.45 m wide, 2 m from the painting) walking past the low green lamp, between it and the
# camera: 0.14 m a frame, 1.4 m/s at the tests' 10 frames a second; frames 3 to 5 hide the lamp wholly or in part
for i in range(8):
    FRAMES.append(("visitor_%d" % i, ("warm", "daylight", "green"), round(0.2 - i / 7.0, 3), 10 + i))


def material(name, colour, emission=0.0):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nodes = m.node_tree.nodes
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    if emission > 0:
        s = nodes.new("ShaderNodeEmission")
        s.inputs["Color"].default_value = (*colour, 1)
        s.inputs["Strength"].default_value = emission
    else:
        s = nodes.new("ShaderNodeBsdfDiffuse")
        s.inputs["Color"].default_value = (*colour, 1)
    m.node_tree.links.new(s.outputs[0], out.inputs["Surface"])
    return m


def glare(scene):
    """The lens's veiling glare in linear light: 0.97 image + 0.03 Gaussian-blurred image."""
    scene.use_nodes = True
    scene.render.use_compositing = True
    tree = scene.node_tree
    tree.nodes.clear()
    layers = tree.nodes.new("CompositorNodeRLayers")
    blur = tree.nodes.new("CompositorNodeBlur")
    blur.filter_type = "GAUSS"
    blur.use_relative = False
    blur.size_x = blur.size_y = 18
    sharp = tree.nodes.new("CompositorNodeMixRGB")   # (1 - 0.03) image + 0.03 blurred
    sharp.blend_type = "MIX"
    sharp.inputs[0].default_value = 0.03
    sharp.use_clamp = False
    out = tree.nodes.new("CompositorNodeComposite")
    tree.links.new(layers.outputs["Image"], blur.inputs["Image"])
    tree.links.new(layers.outputs["Image"], sharp.inputs[1])
    tree.links.new(blur.outputs["Image"], sharp.inputs[2])
    tree.links.new(sharp.outputs["Image"], out.inputs["Image"])


def box(name, centre, size, mat):
    bpy.ops.mesh.primitive_cube_add(location=centre)
    o = bpy.context.object
    o.name = name
    o.scale = (size[0] / 2, size[1] / 2, size[2] / 2)
    o.data.materials.append(mat)
    return o


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = SAMPLES
    scene.cycles.use_denoising = False
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.max_bounces = 4
    scene.render.resolution_x, scene.render.resolution_y = W, H
    scene.render.resolution_percentage = 100
    scene.render.dither_intensity = 0.0
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.color_depth = "8"
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.display_settings.display_device = "sRGB"
    glare(scene)
    world = bpy.data.worlds.new("dark")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world

    bpy.ops.object.camera_add(location=(0, 0, 0.01), rotation=(0, math.pi, 0))   # looks along +z, up +y
    cam = bpy.context.object
    cam.data.sensor_fit = "HORIZONTAL"
    cam.data.angle = math.radians(FOV_DEG)
    cam.data.clip_start = 0.005
    scene.camera = cam

    wall = material("wall", (0.45, 0.45, 0.45))
    floor = material("floor", (0.30, 0.24, 0.18))
    # the room: 6 m wide, 3 m high, 7 m deep, the painting's wall at z = 0 (behind the camera)
    box("back", (0, 0, 7.1), (6.4, 3.4, 0.2), wall)
    box("left", (3.1, 0, 3.5), (0.2, 3.4, 7.4), wall)
    box("right", (-3.1, 0, 3.5), (0.2, 3.4, 7.4), wall)
    box("ceiling", (0, 1.6, 3.5), (6.4, 0.2, 7.4), wall)
    box("floor", (0, -1.6, 3.5), (6.4, 0.2, 7.4), floor)
    box("front", (0, 0, -0.1), (6.4, 3.4, 0.2), wall)
    lamps = {}
    for name, pos, colour, strength, radius in LAMPS:
        bpy.ops.mesh.primitive_uv_sphere_add(radius=radius, location=pos, segments=48, ring_count=24)
        o = bpy.context.object
        o.name = name
        o.data.materials.append(material("lamp_" + name, colour, strength))
        lamps[name] = o
    visitor = box("visitor", (0, -0.6, 2.0), (0.45, 1.8, 0.3), material("coat", (0.06, 0.05, 0.05)))
    return scene, lamps, visitor


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    out = os.path.abspath(argv[0] if argv else ".")
    only = argv[argv.index("--only") + 1] if "--only" in argv else None
    os.makedirs(out, exist_ok=True)
    scene, lamps, visitor = build()
    with open(os.path.join(out, "lamps.csv"), "w") as f:
        f.write("name,x,y,z,r,g,b,strength,radius\n")
        for name, pos, colour, strength, radius in LAMPS:
            f.write("%s,%g,%g,%g,%g,%g,%g,%g,%g\n" % (name, *pos, *colour, strength, radius))
    with open(os.path.join(out, "frames.csv"), "w") as f:
        f.write("frame,lamps_on,visitor_x\n")
        for name, on, vx, seed in FRAMES:
            f.write("%s,%s,%s\n" % (name, " ".join(on), "" if vx is None else "%g" % vx))
    for name, on, vx, seed in FRAMES:
        if only and name != only:
            continue
        for lamp, o in lamps.items():
            o.hide_render = lamp not in on
        visitor.hide_render = vx is None
        if vx is not None:
            visitor.location = (vx, -0.6, 2.0)
        scene.cycles.seed = seed
        scene.render.filepath = os.path.join(out, name + ".png")
        bpy.ops.render.render(write_still=True)


main()
