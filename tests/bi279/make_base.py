# SPDX-License-Identifier: MIT
# Builds tests/bi279/base.blend, the scene every case's scene.py starts from: the same scene as
# Blender 2.67's factory startup file (the default cube, its material, the lamp, the camera,
# the world, the render settings) as far as the cases and the render use it, made here from
# nothing with bpy so that the file is Lucerna's own (MIT) instead of Blender's GPL startup.
# Every value below was printed with bpy from the 2.67 startup file loaded in Blender 2.79
# (after 2.79's versioning); everything not listed is what 2.79 gives a new datablock, which
# is the same as in that file. Run by regen.sh when base.blend is missing:
#
#   bin/blender -b --factory-startup -noaudio --python tests/bi279/make_base.py [-- OUT.blend]
import bpy, os, sys

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "base.blend")
if "--" in sys.argv and sys.argv.index("--") + 1 < len(sys.argv):
    out = os.path.abspath(sys.argv[sys.argv.index("--") + 1])

# Start empty: a new scene (DNA defaults) replaces the factory one, and every object, mesh,
# material, lamp, camera, world, texture and line style of the factory startup is removed.
old = bpy.context.scene
sc = bpy.data.scenes.new("Scene.new")
for w in bpy.context.window_manager.windows:
    w.screen.scene = sc
bpy.data.scenes.remove(old, do_unlink=True)
sc.name = "Scene"
for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.materials, bpy.data.lamps,
             bpy.data.cameras, bpy.data.worlds, bpy.data.textures, bpy.data.linestyles):
    for x in list(coll):
        coll.remove(x, do_unlink=True)

# The cube: the 2.67 startup's vertices (float32 as stored, not exactly +-1), edges and faces
# in its order (faces with their first corner), flat shaded.
V = [(1.0, 0.9999999403953552, -1.0), (1.0, -1.0, -1.0), (-1.0000001192092896, -0.9999998211860657, -1.0),
     (-0.9999996423721313, 1.0000003576278687, -1.0), (1.0000004768371582, 0.999999463558197, 1.0),
     (0.9999993443489075, -1.0000005960464478, 1.0), (-1.0000003576278687, -0.9999996423721313, 1.0),
     (-0.9999999403953552, 1.0, 1.0)]
E = [(0, 1), (0, 3), (0, 4), (1, 2), (1, 5), (2, 3), (2, 6), (3, 7), (4, 5), (4, 7), (5, 6), (6, 7)]
F = [(0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (4, 0, 3, 7)]
me = bpy.data.meshes.new("Cube")
me.from_pydata(V, E, F)
EI = {frozenset(e): i for i, e in enumerate(E)}
for p in me.polygons:                    # from_pydata leaves the corners' edges unset
    for k in range(p.loop_start, p.loop_start + p.loop_total):
        nxt = p.loop_start + (k - p.loop_start + 1) % p.loop_total
        me.loops[k].edge_index = EI[frozenset((me.loops[k].vertex_index, me.loops[nxt].vertex_index))]
me.update()
mat = bpy.data.materials.new("Material")
me.materials.append(mat)
slot = mat.texture_slots.add()           # the startup's material has one slot, texture "Tex"
slot.texture = bpy.data.textures.new("Tex", 'NONE')   # of type None (no effect)

# Objects in the startup's scene order Cube, Lamp, Camera (export.py writes them in that order;
# linking puts an object first).
cube = bpy.data.objects.new("Cube", me)
lamp = bpy.data.objects.new("Lamp", bpy.data.lamps.new("Lamp", 'POINT'))
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
for o in (cam, lamp, cube):
    sc.objects.link(o)
sc.camera = cam
sc.world = bpy.data.worlds.new("World")
lamp.location = (4.076245307922363, 1.0054539442062378, 5.903861999511719)
lamp.rotation_euler = (0.6503279805183411, 0.055217113345861435, 1.8663908243179321)
cam.location = (7.481131553649902, -6.5076398849487305, 5.34366512298584)
cam.rotation_euler = (1.1093189716339111, 0.010816991329193115, 0.8149281740188599)

# Every other value in which the 2.67 startup differs from 2.79's new datablocks.
ROOTS = {"scene": lambda n: sc, "obj": lambda n: bpy.data.objects[n],
         "data": lambda n: bpy.data.objects[n].data, "mat": lambda n: bpy.data.materials[n]}
VALUES = [
    ('scene.camera.lock_rotations_4d', False),
    ('scene.camera.empty_draw_type', 'ARROWS'),
    ('scene.camera.color', (0.0, 0.0, 0.0, 0.0)),
    ('scene.camera.field.seed', 2),
    ('scene.camera.draw_type', 'WIRE'),
    ('scene.world.horizon_color', (0.05087608844041824, 0.05087608844041824, 0.05087608844041824)),
    ('scene.world.zenith_color', (0.010022825561463833, 0.010022825561463833, 0.010022825561463833)),
    ('scene.world.light_settings.threshold', 0.004999999888241291),
    ('scene.render.image_settings.color_mode', 'RGB'),
    ('scene.render.image_settings.compression', 90),
    ('scene.render.image_settings.exr_codec', 'ZIP'),
    ('scene.render.tile_x', 64),
    ('scene.render.tile_y', 64),
    ('scene.render.filepath', '/tmp/'),
    ('scene.render.use_stamp_memory', False),
    ('scene.render.layers[0].pass_alpha_threshold', 0.0),
    ('scene.render.layers[0].freestyle_settings.sphere_radius', 0.0),
    ('scene.render.layers[0].freestyle_settings.crease_angle', 2.3462471961975098),
    ('scene.render.simplify_subdivision_render', 6),
    ('scene.render.simplify_child_particles_render', 1.0),
    ('data[Camera].ortho_scale', 7.314285755157471),
    ('data[Camera].gpu_dof.blades', 0),
    ('obj[Cube].lock_rotations_4d', False),
    ('obj[Cube].empty_draw_type', 'ARROWS'),
    ('obj[Cube].field.seed', 72),
    ('data[Cube].show_double_sided', True),
    ('mat[Material].raytrace_mirror.gloss_anisotropic', 1.0),
    ('mat[Material].subsurface_scattering.color', (0.6038274168968201, 0.6038274168968201, 0.6038274168968201)),
    ('mat[Material].strand.size_min', 1.0),
    ('mat[Material].texture_slots[0].texture_coords', 'ORCO'),
    ('mat[Material].texture_slots[0].use_map_to_bounds', False),
    ('mat[Material].texture_slots[0].bump_objectspace', 'BUMP_VIEWSPACE'),
    ('mat[Material].line_color', (0.0, 0.0, 0.0, 1.0)),
    ('obj[Lamp].lock_rotations_4d', False),
    ('obj[Lamp].empty_draw_type', 'ARROWS'),
    ('obj[Lamp].color', (0.0, 0.0, 0.0, 0.0)),
    ('obj[Lamp].field.seed', 2),
    ('data[Lamp].distance', 29.999982833862305),
    ('data[Lamp].constant_coefficient', 0.0),
    ('data[Lamp].use_shadow', True),
    ('data[Lamp].shadow_method', 'RAY_SHADOW'),
    ('data[Lamp].shadow_buffer_size', 2880),
    ('data[Lamp].shadow_buffer_clip_start', 1.0007989406585693),
    ('data[Lamp].shadow_buffer_clip_end', 30.00200080871582),
]
for path, value in VALUES:
    head, *rest = path.split(".")
    root = head.split("[")[0]
    target = ROOTS[root](head[len(root) + 1:-1] if "[" in head else None)
    *walk, attr = rest
    for step in walk:
        name, _, index = step.partition("[")
        target = getattr(target, name)
        if index:
            target = target[int(index[:-1])]
    setattr(target, attr, value)

# The lamp is a Point lamp, but it keeps the Spot and Area values of the startup file too
# (cases re-type it): those differing from a new lamp's.
for kind, attr, value in (('SPOT', 'spot_size', 1.3089969158172607), ('AREA', 'shape', 'RECTANGLE')):
    lamp.data.type = kind
    setattr(bpy.data.lamps["Lamp"], attr, value)
lamp.data.type = 'POINT'

bpy.ops.wm.save_as_mainfile(filepath=out, check_existing=False)
print("make_base.py: wrote " + out)
