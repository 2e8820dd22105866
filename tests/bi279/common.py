# Helpers shared by the cases' scene.py scripts (run inside Blender 2.79 by export.py).
import bpy

def frame(aa=True, filt='MITCHELL', osa=8, x=160, y=120):
    """The render settings every case starts from: x × y at 100 %, AA as given."""
    r = bpy.context.scene.render
    r.resolution_x, r.resolution_y, r.resolution_percentage = x, y, 100
    r.use_antialiasing = aa
    r.antialiasing_samples = str(osa)
    r.pixel_filter_type = filt
    r.dither_intensity = 0.0
    return r

def lamp():
    return bpy.data.objects['Lamp'].data

def material():
    return bpy.data.materials['Material']

def floor_sphere_box(smooth=True):
    """The startup scene with its cube made a box (scaled 0.6, moved), a floor (plane of radius
    4 at z = -1) and a smooth UV sphere (32 × 16, radius 1), all built by Blender's own
    primitive operators. Floor and box use the startup's "Material", the sphere a red copy."""
    box = bpy.data.objects['Cube']
    box.location = (1.3, -1.4, -0.4)
    box.scale = (0.6, 0.6, 0.6)
    bpy.ops.mesh.primitive_plane_add(radius=4, location=(0, 0, -1))
    floor = bpy.context.active_object
    floor.name = 'Floor'
    floor.data.materials.append(material())
    bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16, size=1, location=(-0.6, 0.9, 0))
    sphere = bpy.context.active_object
    sphere.name = 'Sphere'
    if smooth:
        for p in sphere.data.polygons:
            p.use_smooth = True
    red = material().copy()
    red.name = 'Red'
    red.diffuse_color = (0.8, 0.15, 0.1)
    sphere.data.materials.append(red)
    return floor, sphere, box
