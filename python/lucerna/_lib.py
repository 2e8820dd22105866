# SPDX-License-Identifier: MIT
"""ctypes declarations of liblucerna.so.0 (include/lucerna/*.h): structs and prototypes."""
import ctypes
import ctypes.util
import os
from ctypes import (CFUNCTYPE, POINTER, Structure, c_bool, c_char, c_char_p, c_double, c_float,
                    c_int, c_longlong, c_size_t, c_uint32, c_uint64, c_ulong, c_void_p)

LC_OK, LC_ERROR_INVALID, LC_ERROR_IO, LC_ERROR_NOMEM, LC_ERROR_INTERRUPTED, LC_ERROR_INTERNAL = range(6)
LC_CURVE_MAX_POINTS, LC_CURVE_TABLE_SIZE = 256, 257
LC_DIAG_FILE_MAX, LC_DIAG_PATH_MAX, LC_DIAG_MESSAGE_MAX = 512, 256, 1024


class Diag(Structure):
    _fields_ = [("status", c_int), ("file", c_char * LC_DIAG_FILE_MAX), ("line", c_int),
                ("column", c_int), ("path", c_char * LC_DIAG_PATH_MAX),
                ("message", c_char * LC_DIAG_MESSAGE_MAX)]


class CurvePoint(Structure):
    _fields_ = [("x", c_float), ("y", c_float), ("handle", c_int)]


class Curve(Structure):
    _fields_ = [("count", c_int), ("points", CurvePoint * LC_CURVE_MAX_POINTS), ("extend", c_int),
                ("use_clip", c_bool), ("table_min", c_float), ("table_max", c_float),
                ("table", c_float * LC_CURVE_TABLE_SIZE), ("ext_in", c_float * 2),
                ("ext_out", c_float * 2)]


class Lamp(Structure):
    """lc_lamp (lucerna/lamp.h): a copy of a scene's lamp; changing it changes nothing in the
    scene (use Scene.set)."""
    _fields_ = [("type", c_int), ("color", c_float * 3), ("energy", c_float),
                ("distance", c_float), ("falloff_type", c_int),
                ("linear_attenuation", c_float), ("quadratic_attenuation", c_float),
                ("constant_coefficient", c_float), ("linear_coefficient", c_float),
                ("quadratic_coefficient", c_float), ("falloff_curve", Curve),
                ("use_sphere", c_bool), ("use_negative", c_bool), ("use_own_layer", c_bool),
                ("use_diffuse", c_bool), ("use_specular", c_bool), ("shadow_method", c_int),
                ("shadow_ray_sample_method", c_int), ("shadow_ray_samples", c_int),
                ("shadow_soft_size", c_float), ("shadow_adaptive_threshold", c_float),
                ("use_only_shadow", c_bool), ("use_shadow_layer", c_bool),
                ("shadow_color", c_float * 3)]


class Material(Structure):
    """lc_material (lucerna/material.h), a copy."""
    _fields_ = [("diffuse_color", c_float * 3), ("diffuse_intensity", c_float),
                ("diffuse_shader", c_int), ("roughness", c_float),
                ("diffuse_toon_size", c_float), ("diffuse_toon_smooth", c_float),
                ("darkness", c_float), ("diffuse_fresnel", c_float),
                ("diffuse_fresnel_factor", c_float), ("specular_color", c_float * 3),
                ("specular_intensity", c_float), ("specular_hardness", c_int),
                ("specular_shader", c_int), ("specular_ior", c_float),
                ("specular_toon_size", c_float), ("specular_toon_smooth", c_float),
                ("specular_slope", c_float), ("ambient", c_float), ("emit", c_float),
                ("use_shadeless", c_bool), ("use_shadows", c_bool), ("use_cast_shadows", c_bool),
                ("use_ray_shadow_bias", c_bool), ("use_full_oversampling", c_bool)]


PROGRESS_FN = CFUNCTYPE(None, c_void_p, c_int, c_int)


class RenderOptions(Structure):
    _fields_ = [("threads", c_int), ("use_region", c_bool), ("region", c_int * 4),
                ("progress", PROGRESS_FN), ("progress_ctx", c_void_p),
                ("cancel", POINTER(c_int)), ("keep_partial", c_bool)]


class RenderStats(Structure):
    _fields_ = [("camera_rays", c_uint64), ("shading_points", c_uint64),
                ("shadow_rays", c_uint64), ("adaptive_early_exits", c_uint64),
                ("lamp_count", c_int), ("lamp_names", POINTER(c_char_p)),
                ("lamp_shadow_rays", POINTER(c_uint64)), ("threads", c_int),
                ("seconds_build", c_double), ("seconds_render", c_double),
                ("triangles", c_uint64)]


class ObjectInfo(Structure):
    _fields_ = [("name", c_char_p), ("type", c_int), ("location", c_float * 3),
                ("rotation_euler", c_float * 3), ("scale", c_float * 3),
                ("has_look_at", c_bool), ("look_at", c_float * 3), ("layers", c_uint32),
                ("material", c_int), ("use_smooth", c_bool)]


class RenderInfo(Structure):
    _fields_ = [("resolution_x", c_int), ("resolution_y", c_int),
                ("resolution_percentage", c_int), ("width", c_int), ("height", c_int),
                ("use_antialiasing", c_bool), ("antialiasing_samples", c_int),
                ("filter_size", c_float), ("use_shadows", c_bool), ("use_raytrace", c_bool),
                ("layers", c_uint32), ("dither_intensity", c_float), ("seed", c_uint32),
                ("threads", c_int)]


def _find_library():
    """$LUCERNA_LIBRARY, else the system's liblucerna.so.0 (ld.so's search path)."""
    path = os.environ.get("LUCERNA_LIBRARY")
    if path:
        return path
    return "liblucerna.so.0"


lib = ctypes.CDLL(_find_library())

_S = c_void_p  # lc_scene *
_I = c_void_p  # lc_image *
_SETS = POINTER(c_char_p)

_PROTOS = {
    "lc_version": (c_char_p, []),
    "lc_status_string": (c_char_p, [c_int]),
    "lc_diag_init": (None, [POINTER(Diag)]),
    "lc_diag_format": (c_char_p, [POINTER(Diag), c_char_p, c_ulong]),
    "lc_scene_open": (c_int, [c_char_p, _SETS, c_int, POINTER(_S), POINTER(Diag)]),
    "lc_scene_open_memory": (c_int, [c_char_p, c_size_t, c_char_p, _SETS, c_int, POINTER(_S),
                                     POINTER(Diag)]),
    "lc_scene_detect_format": (c_int, [c_char_p, c_size_t]),
    "lc_scene_destroy": (None, [_S]),
    "lc_scene_compat": (c_int, [_S]),
    "lc_scene_output_size": (None, [_S, POINTER(c_int), POINTER(c_int)]),
    "lc_scene_object_count": (c_int, [_S]),
    "lc_scene_object_name": (c_char_p, [_S, c_int]),
    "lc_scene_find_object": (c_int, [_S, c_char_p]),
    "lc_scene_get_object": (c_int, [_S, c_int, POINTER(ObjectInfo), POINTER(Diag)]),
    "lc_scene_get_lamp": (c_int, [_S, c_char_p, POINTER(Lamp), POINTER(Diag)]),
    "lc_scene_material_count": (c_int, [_S]),
    "lc_scene_material_name": (c_char_p, [_S, c_int]),
    "lc_scene_get_material": (c_int, [_S, c_char_p, POINTER(Material), POINTER(Diag)]),
    "lc_scene_get_render": (None, [_S, POINTER(RenderInfo)]),
    "lc_scene_apply_sets": (c_int, [_S, _SETS, c_int, POINTER(Diag)]),
    "lc_scene_set_float": (c_int, [_S, c_char_p, c_double, POINTER(Diag)]),
    "lc_scene_set_int": (c_int, [_S, c_char_p, c_longlong, POINTER(Diag)]),
    "lc_scene_set_bool": (c_int, [_S, c_char_p, c_bool, POINTER(Diag)]),
    "lc_scene_set_string": (c_int, [_S, c_char_p, c_char_p, POINTER(Diag)]),
    "lc_scene_set_floats": (c_int, [_S, c_char_p, POINTER(c_float), c_int, POINTER(Diag)]),
    "lc_lamp_init": (None, [POINTER(Lamp), c_int]),
    "lc_lamp_visibility": (c_float, [POINTER(Lamp), c_int, c_float]),
    "lc_lamp_apply_sets": (c_int, [POINTER(Lamp), c_int, _SETS, c_int, POINTER(Diag)]),
    "lc_compat_parse": (c_int, [c_char_p, POINTER(c_int)]),
    "lc_render_options_init": (None, [POINTER(RenderOptions)]),
    "lc_render_stats_init": (None, [POINTER(RenderStats)]),
    "lc_render_stats_free": (None, [POINTER(RenderStats)]),
    "lc_render": (c_int, [_S, POINTER(RenderOptions), POINTER(_I), POINTER(RenderStats),
                          POINTER(Diag)]),
    "lc_render_into": (c_int, [_S, POINTER(RenderOptions), POINTER(c_float), c_size_t, c_size_t,
                               POINTER(c_int), POINTER(c_int), POINTER(RenderStats),
                               POINTER(Diag)]),
    "lc_render_write": (c_int, [_S, _I, c_char_p, c_int, c_int, c_int, POINTER(Diag)]),
    "lc_render_image_width": (c_int, [_I]),
    "lc_render_image_height": (c_int, [_I]),
    "lc_render_image_pixels": (POINTER(c_float), [_I]),
    "lc_render_image_destroy": (None, [_I]),
}
for _name, (_res, _args) in _PROTOS.items():
    _f = getattr(lib, _name)
    _f.restype = _res
    _f.argtypes = _args


def sets_array(sets):
    """A C array of "KEY=VALUE" byte strings (and its length) from a list of str."""
    sets = list(sets or [])
    arr = (c_char_p * max(1, len(sets)))(*[s.encode() for s in sets])
    return arr, len(sets)
