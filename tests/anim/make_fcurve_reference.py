# SPDX-License-Identifier: MIT
# Writes fcurve_reference.txt: F-Curves built in Blender 2.79 with bpy, their keyframes as
# stored, and Blender's own FCurve.evaluate() at many frames. Run with the bi279 build:
#   bin/blender -b --factory-startup -noaudio --python make_fcurve_reference.py -- OUT.txt
import bpy, sys

out = open(sys.argv[sys.argv.index("--") + 1], "w")
ob = bpy.data.objects["Cube"]
ob.animation_data_create()
act = bpy.data.actions.new("Ref")
ob.animation_data.action = act

# (name, extrapolation, [(x, y, (lx, ly), (rx, ry), interpolation)])
curves = [
    ("ease", "CONSTANT", [(1, 0, (-2, 0), (4, 0), "BEZIER"), (20, 10, (15, 10), (25, 10), "BEZIER")]),
    ("overlong", "CONSTANT", [(1, 0, (-10, -5), (30, 8), "BEZIER"), (11, 3, (-5, 9), (40, 3), "BEZIER"),
                              (30, -2, (20, -9), (35, 4), "BEZIER")]),
    ("skewed", "LINEAR", [(0, 1, (-3, 0), (2, 4), "BEZIER"), (7, -2, (6.5, -6), (8, 1), "LINEAR"),
                          (12, 5, (10, 5), (14, 5), "CONSTANT"), (18, 0, (17, 2), (21, -3), "BEZIER")]),
    ("lin-end", "LINEAR", [(2, 3, (0, 4), (4, 2), "LINEAR"), (10, 7, (8, 6), (12, 8), "LINEAR")]),
    ("bez-end", "LINEAR", [(5, 1, (3, 3), (6, 0), "BEZIER"), (9, 4, (8, 4.5), (13, 2), "BEZIER")]),
    ("const-end", "LINEAR", [(5, 1, (3, 3), (6, 0), "CONSTANT"), (9, 4, (8, 4.5), (13, 2), "CONSTANT")]),
    ("single", "LINEAR", [(3, 2.5, (1, 1), (5, 4), "BEZIER")]),
    ("single-lin", "LINEAR", [(3, 2.5, (1, 1), (5, 4), "LINEAR")]),
    ("steep", "CONSTANT", [(0, 0, (0, 0), (0.1, 50), "BEZIER"), (3, 1, (2.9, -50), (3, 1), "BEZIER"),
                           (6, 0, (4, 0), (8, 0), "BEZIER")]),
]
index = 0
for name, extrap, keys in curves:
    fc = act.fcurves.new("location" if index < 3 else "scale" if index < 6 else "rotation_euler", index % 3)
    index += 1
    fc.keyframe_points.add(len(keys))
    for kp, (x, y, l, r, ipo) in zip(fc.keyframe_points, keys):
        kp.co = (x, y)
        kp.handle_left_type = "FREE"
        kp.handle_right_type = "FREE"
        kp.handle_left = l
        kp.handle_right = r
        kp.interpolation = ipo
    fc.extrapolation = extrap
    out.write("curve %s %s\n" % (name, extrap))
    for kp in fc.keyframe_points:
        out.write("key %r %r %r %r %r %r %s\n" % (kp.co[0], kp.co[1], kp.handle_left[0], kp.handle_left[1],
                                                  kp.handle_right[0], kp.handle_right[1], kp.interpolation))
    lo, hi = keys[0][0] - 6, keys[-1][0] + 6
    steps = 400
    for i in range(steps + 1):
        f = lo + (hi - lo) * i / steps
        out.write("sample %r %r\n" % (f, fc.evaluate(f)))
    out.write("end\n")
out.close()
