# SPDX-License-Identifier: MIT
# The F-Curve evaluator against Blender 2.79's values and a de Casteljau reference.
lc_test(fcurve anim/test_fcurve.c unit lc_scene)
