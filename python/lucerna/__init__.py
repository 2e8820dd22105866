# SPDX-License-Identifier: MIT
"""Lucerna from Python: Blender Internal's lamps over liblucerna.so.0 (ctypes, no compiled
extension).

    import lucerna
    scene = lucerna.Scene.open("examples/receding-spheres.yaml",
                               sets=["render.resolution_percentage=25"])
    scene.set("objects.Lamp.lamp.falloff_type", "INVERSE_SQUARE")
    pixels = scene.render()            # numpy float32 array, height x width x RGBA
    scene.render_image().write("out.png")

Errors raise lucerna.Error, whose .status, .file, .line, .column, .path and .message are the
library's diagnostic; str(error) is "file:line:column: error: path: message". A Scene may be
rendered from several threads at once (the render releases the GIL); Scene.set must not run
while a render of the same scene does.
"""
import ctypes
import weakref

from . import _lib
from ._lib import Lamp, Material, lib

__all__ = ["Error", "Scene", "Image", "Cancel", "Lamp", "Material", "version", "visibility",
           "default_lamp", "COMPAT_249", "COMPAT_279"]

COMPAT_249, COMPAT_279 = 0, 1
OBJECT_MESH, OBJECT_LAMP = 0, 1


def version():
    """The library's version, "0.1.0"."""
    return lib.lc_version().decode()


class Error(Exception):
    """A failed library call: status (LC_ERROR_*), file, line, column, path, message."""

    def __init__(self, status, diag=None):
        self.status = status
        if diag is not None and diag.status != _lib.LC_OK:
            buf = ctypes.create_string_buffer(2048)
            text = lib.lc_diag_format(ctypes.byref(diag), buf, len(buf)).decode(errors="replace")
            self.file = diag.file.decode(errors="replace")
            self.line, self.column = diag.line, diag.column
            self.path = diag.path.decode(errors="replace")
            self.message = diag.message.decode(errors="replace")
        else:
            text = lib.lc_status_string(status).decode()
            self.file, self.line, self.column, self.path, self.message = "", 0, 0, "", text
        super().__init__(text)


def _check(status, diag):
    if status != _lib.LC_OK:
        raise Error(status, diag)


def _diag():
    d = _lib.Diag()
    lib.lc_diag_init(ctypes.byref(d))
    return d


class Cancel:
    """A cancel flag for Scene.render: call .cancel() from any thread (or a progress
    callback) and the render stops within a pixel per thread, raising Error
    (status LC_ERROR_INTERRUPTED)."""

    def __init__(self):
        self._flag = ctypes.c_int(0)

    def cancel(self):
        self._flag.value = 1

    @property
    def cancelled(self):
        return self._flag.value != 0


def _options(threads, region, progress, cancel):
    opt = _lib.RenderOptions()
    lib.lc_render_options_init(ctypes.byref(opt))
    opt.threads = int(threads)
    if region is not None:
        x0, y0, x1, y1 = (int(v) for v in region)
        opt.use_region = True
        opt.region[:] = [x0, y0, x1, y1]
    keep = []
    if progress is not None:
        def call(_ctx, done, total):
            try:
                progress(done, total)
            except Exception:  # an exception cannot cross the C render loop
                pass
        fn = _lib.PROGRESS_FN(call)
        keep.append(fn)
        opt.progress = fn
    if cancel is not None:
        opt.cancel = ctypes.pointer(cancel._flag)
        keep.append(cancel)
    return opt, keep


def _stats_dict(st):
    return {
        "camera_rays": st.camera_rays, "shading_points": st.shading_points,
        "shadow_rays": st.shadow_rays, "adaptive_early_exits": st.adaptive_early_exits,
        "lamps": {st.lamp_names[i].decode(): st.lamp_shadow_rays[i] for i in range(st.lamp_count)},
        "threads": st.threads, "seconds_build": st.seconds_build,
        "seconds_render": st.seconds_render, "triangles": st.triangles,
        "shadow_calls": st.shadow_calls, "shadow_calls_culled_lit": st.shadow_calls_culled_lit,
        "shadow_calls_culled_occluded": st.shadow_calls_culled_occluded,
        "shadow_calls_unused": st.shadow_calls_unused,
    }


class Image:
    """A rendered float RGBA image (lc_image), row 0 at the top."""

    def __init__(self, scene, handle, origin=(0, 0)):
        self._scene = scene  # keeps the scene alive as long as the image
        self._h = handle
        self._origin = origin
        # weakref.finalize, not __del__: also runs, in order, at interpreter exit
        self._free = weakref.finalize(self, lib.lc_render_image_destroy, handle)

    @property
    def width(self):
        return lib.lc_render_image_width(self._h)

    @property
    def height(self):
        return lib.lc_render_image_height(self._h)

    def to_numpy(self):
        """A copy of the pixels: numpy float32 array of shape (height, width, 4)."""
        import numpy
        n = self.width * self.height * 4
        buf = ctypes.cast(lib.lc_render_image_pixels(self._h), ctypes.POINTER(ctypes.c_float * n))
        return numpy.frombuffer(buf.contents, dtype=numpy.float32).reshape(
            self.height, self.width, 4).copy()

    def write(self, path, depth=8):
        """Writes .png (depth 8 or 16), .exr or .pfm as `lucerna render -o` does."""
        d = _diag()
        _check(lib.lc_render_write(self._scene._h, self._h, str(path).encode(), int(depth),
                                   self._origin[0], self._origin[1], ctypes.byref(d)), d)


class Scene:
    """A loaded scene (lc_scene). Open one with Scene.open(path) or Scene.from_string(text)."""

    def __init__(self, handle):
        self._h = handle
        self._free = weakref.finalize(self, lib.lc_scene_destroy, handle)

    @classmethod
    def open(cls, path, sets=()):
        """A scene file (YAML, JSON or a Blender .blend, detected from its bytes) with --set options."""
        arr, n = _lib.sets_array(sets)
        h = ctypes.c_void_p()
        d = _diag()
        _check(lib.lc_scene_open(str(path).encode(), arr, n, ctypes.byref(h), ctypes.byref(d)), d)
        return cls(h)

    @classmethod
    def from_string(cls, text, name="<string>", sets=()):
        """A scene from text (str or bytes); `name` is what errors cite and the base of
        relative mesh file paths."""
        data = text.encode() if isinstance(text, str) else bytes(text)
        arr, n = _lib.sets_array(sets)
        h = ctypes.c_void_p()
        d = _diag()
        _check(lib.lc_scene_open_memory(data, len(data), name.encode(), arr, n, ctypes.byref(h),
                                        ctypes.byref(d)), d)
        return cls(h)

    def close(self):
        """Frees the scene now (otherwise when it is no longer referenced). Images rendered
        from it keep it alive until they go."""
        self._free()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ---- looking up
    @property
    def compat(self):
        return lib.lc_scene_compat(self._h)

    @property
    def size(self):
        """(width, height) of the output image."""
        w, h = ctypes.c_int(), ctypes.c_int()
        lib.lc_scene_output_size(self._h, ctypes.byref(w), ctypes.byref(h))
        return w.value, h.value

    @property
    def objects(self):
        """Object names in file order."""
        return [lib.lc_scene_object_name(self._h, i).decode()
                for i in range(lib.lc_scene_object_count(self._h))]

    def object(self, name):
        """A dict: name, type ("MESH"/"LAMP"), location, rotation_euler, scale, look_at
        (None unless set), layers (list), material (name or None), use_smooth."""
        i = lib.lc_scene_find_object(self._h, name.encode())
        if i < 0:
            raise KeyError(name)
        info = _lib.ObjectInfo()
        d = _diag()
        _check(lib.lc_scene_get_object(self._h, i, ctypes.byref(info), ctypes.byref(d)), d)
        mat = None
        if info.type == OBJECT_MESH and info.material >= 0:
            mat = lib.lc_scene_material_name(self._h, info.material).decode()
        return {"name": info.name.decode(), "type": "LAMP" if info.type == OBJECT_LAMP else "MESH",
                "location": list(info.location), "rotation_euler": list(info.rotation_euler),
                "scale": list(info.scale),
                "look_at": list(info.look_at) if info.has_look_at else None,
                "layers": [b for b in range(20) if info.layers >> b & 1],
                "material": mat, "use_smooth": bool(info.use_smooth)}

    @property
    def lamps(self):
        return [n for n in self.objects if self.object(n)["type"] == "LAMP"]

    def lamp(self, name):
        """The lc_lamp of LAMP object `name` (a copy)."""
        lamp = Lamp()
        d = _diag()
        _check(lib.lc_scene_get_lamp(self._h, name.encode(), ctypes.byref(lamp), ctypes.byref(d)), d)
        return lamp

    @property
    def materials(self):
        return [lib.lc_scene_material_name(self._h, i).decode()
                for i in range(lib.lc_scene_material_count(self._h))]

    def material(self, name=None):
        """The lc_material named `name` (None: the default material), a copy."""
        m = Material()
        d = _diag()
        _check(lib.lc_scene_get_material(self._h, name.encode() if name else None,
                                         ctypes.byref(m), ctypes.byref(d)), d)
        return m

    @property
    def render_settings(self):
        """A dict of the render settings (resolution_x, …, width, height, seed, threads)."""
        r = _lib.RenderInfo()
        lib.lc_scene_get_render(self._h, ctypes.byref(r))
        out = {k: getattr(r, k) for k, _ in _lib.RenderInfo._fields_}
        out["layers"] = [b for b in range(20) if r.layers >> b & 1]
        return out

    def visibility(self, lamp, distance):
        """The lamp's distance factor (falloff and Sphere clip) at `distance` from it."""
        l = self.lamp(lamp)
        return lib.lc_lamp_visibility(ctypes.byref(l), self.compat, float(distance))

    # ---- changing
    def set(self, key, value):
        """Changes one --set key, validated as the scene file's key would be: bool, int, float,
        str (enum names, material names) or a sequence of numbers."""
        d = _diag()
        k = key.encode()
        if isinstance(value, bool):
            st = lib.lc_scene_set_bool(self._h, k, value, ctypes.byref(d))
        elif isinstance(value, int):
            st = lib.lc_scene_set_int(self._h, k, value, ctypes.byref(d))
        elif isinstance(value, float):
            st = lib.lc_scene_set_float(self._h, k, value, ctypes.byref(d))
        elif isinstance(value, str):
            st = lib.lc_scene_set_string(self._h, k, value.encode(), ctypes.byref(d))
        else:
            vals = [float(v) for v in value]
            arr = (ctypes.c_float * max(1, len(vals)))(*vals)
            st = lib.lc_scene_set_floats(self._h, k, arr, len(vals), ctypes.byref(d))
        _check(st, d)

    def apply_sets(self, sets):
        """"KEY=VALUE" strings, as `lucerna --set`."""
        arr, n = _lib.sets_array(sets)
        d = _diag()
        _check(lib.lc_scene_apply_sets(self._h, arr, n, ctypes.byref(d)), d)

    # ---- rendering
    def render(self, threads=0, region=None, progress=None, cancel=None, stats=None):
        """Renders into a new numpy float32 array (height, width, 4): linear RGBA, row 0 at the
        top. region = (x0, y0, x1, y1); progress(done, total) is called after each tile;
        cancel is a lucerna.Cancel; stats, a dict, receives the work counts."""
        import numpy
        w, h = self.size
        if region is not None:
            w, h = region[2] - region[0], region[3] - region[1]
        out = numpy.zeros((max(h, 1), max(w, 1), 4), dtype=numpy.float32)
        opt, keep = _options(threads, region, progress, cancel)
        st = _lib.RenderStats()
        lib.lc_render_stats_init(ctypes.byref(st))
        d = _diag()
        ow, oh = ctypes.c_int(), ctypes.c_int()
        try:
            status = lib.lc_render_into(self._h, ctypes.byref(opt),
                                        out.ctypes.data_as(ctypes.POINTER(ctypes.c_float)),
                                        out.size, 0, ctypes.byref(ow), ctypes.byref(oh),
                                        ctypes.byref(st), ctypes.byref(d))
            _check(status, d)
            if stats is not None:
                stats.update(_stats_dict(st))
        finally:
            lib.lc_render_stats_free(ctypes.byref(st))
        del keep
        return out

    def render_image(self, threads=0, region=None, progress=None, cancel=None, stats=None):
        """Renders into an Image, which can be written (Image.write) as the CLI writes it."""
        opt, keep = _options(threads, region, progress, cancel)
        st = _lib.RenderStats()
        lib.lc_render_stats_init(ctypes.byref(st))
        d = _diag()
        img = ctypes.c_void_p()
        try:
            _check(lib.lc_render(self._h, ctypes.byref(opt), ctypes.byref(img), ctypes.byref(st),
                                 ctypes.byref(d)), d)
            if stats is not None:
                stats.update(_stats_dict(st))
        finally:
            lib.lc_render_stats_free(ctypes.byref(st))
        del keep
        return Image(self, img, (region[0], region[1]) if region is not None else (0, 0))


def default_lamp(compat=COMPAT_249, sets=()):
    """A new point lamp of that release, with "KEY=VALUE" changes (lucerna falloff --set)."""
    lamp = Lamp()
    lib.lc_lamp_init(ctypes.byref(lamp), compat)
    if sets:
        arr, n = _lib.sets_array(sets)
        d = _diag()
        _check(lib.lc_lamp_apply_sets(ctypes.byref(lamp), compat, arr, n, ctypes.byref(d)), d)
    return lamp


def visibility(lamp, distance, compat=COMPAT_249):
    """lc_lamp_visibility: the distance factor of `lamp` at `distance` (a number or a
    sequence: then a list)."""
    if isinstance(distance, (int, float)):
        return lib.lc_lamp_visibility(ctypes.byref(lamp), compat, float(distance))
    return [lib.lc_lamp_visibility(ctypes.byref(lamp), compat, float(r)) for r in distance]


def parse_compat(text):
    c = ctypes.c_int()
    if lib.lc_compat_parse(str(text).encode(), ctypes.byref(c)) != _lib.LC_OK:
        raise ValueError("expected 2.49 or 2.79; got %r" % (text,))
    return c.value
