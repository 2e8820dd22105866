# SPDX-License-Identifier: MIT
# Writes primitives/NAME.txt: the mesh Blender 2.79's bpy.ops.mesh.primitive_*_add builds with
# the parameters below, as Blender stores it (vertex order, polygon order, first corner). Run
# by regen.sh inside Blender 2.79 on base.blend. Format: "v X Y Z" per vertex (repr of
# the float32), "f I J K ..." per polygon; the first line names the Lucerna primitive.
import bpy, os

CASES = [
    ("plane", "{primitive: PLANE}", lambda: bpy.ops.mesh.primitive_plane_add()),
    ("plane-r2", "{primitive: PLANE, radius: 2.5}", lambda: bpy.ops.mesh.primitive_plane_add(radius=2.5)),
    ("cube", "{primitive: CUBE}", lambda: bpy.ops.mesh.primitive_cube_add()),
    ("uv-sphere", "{primitive: UV_SPHERE}", lambda: bpy.ops.mesh.primitive_uv_sphere_add()),
    ("uv-sphere-7x5", "{primitive: UV_SPHERE, segments: 7, ring_count: 5, size: 1.5}",
     lambda: bpy.ops.mesh.primitive_uv_sphere_add(segments=7, ring_count=5, size=1.5)),
    ("uv-sphere-3x3", "{primitive: UV_SPHERE, segments: 3, ring_count: 3}",
     lambda: bpy.ops.mesh.primitive_uv_sphere_add(segments=3, ring_count=3)),
    ("ico-sphere-1", "{primitive: ICO_SPHERE, subdivisions: 1}",
     lambda: bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=1)),
    ("ico-sphere", "{primitive: ICO_SPHERE}", lambda: bpy.ops.mesh.primitive_ico_sphere_add()),
    ("ico-sphere-3", "{primitive: ICO_SPHERE, subdivisions: 3, size: 0.8}",
     lambda: bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3, size=0.8)),
    ("cylinder", "{primitive: CYLINDER}", lambda: bpy.ops.mesh.primitive_cylinder_add()),
    ("cylinder-5", "{primitive: CYLINDER, vertices: 5, radius: 0.5, depth: 3}",
     lambda: bpy.ops.mesh.primitive_cylinder_add(vertices=5, radius=0.5, depth=3)),
    ("grid", "{primitive: GRID}", lambda: bpy.ops.mesh.primitive_grid_add()),
    ("grid-4x3", "{primitive: GRID, x_subdivisions: 4, y_subdivisions: 3, radius: 2}",
     lambda: bpy.ops.mesh.primitive_grid_add(x_subdivisions=4, y_subdivisions=3, radius=2)),
]

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "primitives")
for name, lucerna, add in CASES:
    add()
    me = bpy.context.active_object.data
    lines = ["primitive " + lucerna]
    lines += ["v %r %r %r" % tuple(v.co) for v in me.vertices]
    lines += ["f " + " ".join(str(i) for i in p.vertices) for p in me.polygons]
    with open(os.path.join(out, name + ".txt"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
