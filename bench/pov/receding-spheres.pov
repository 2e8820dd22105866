// examples/receding-spheres.yaml for POV-Ray 3.7, for bench/run.py. The geometry is Lucerna's
// own triangles (written by `embree_limit pov-mesh` into lc_mesh.inc, found through +L), Blender
// (x, y, z) as POV (x, z, y). The light is chosen on the command line with Declare=LIGHT=0|1|2:
//   0  point light (hard shadows)
//   1  area_light 16 x 16 circular orient, no adaptive: all 256 shadow rays
//   2  the same with adaptive 1
// Declare=GRID=N makes the area light N x N (the converged reference of bench/run.py: 64).
// BI Inverse Linear with Dist D and energy E is E·D/(D + r); POV's fade is
// 2 / (1 + (r / fade_distance)^fade_power), so fade_distance D fade_power 1 at colour E/2.
#version 3.7;
#ifndef (LIGHT) #declare LIGHT = 0; #end
#ifndef (SOFT) #declare SOFT = 1.0; #end   // BI Soft Size: the disc diameter
#ifndef (GRID) #declare GRID = 16; #end

global_settings { assumed_gamma 1.0 ambient_light 0 max_trace_level 1 }
background { rgb <0.05, 0.05, 0.08> }

// BI camera: lens 35 mm on a 32 mm sensor, width-fit: horizontal angle 2·atan(16/35).
camera {
  perspective
  location <14, 7, -13>
  look_at <5, 0.5, 4>
  right x * image_width / image_height
  up y
  angle 2 * degrees(atan2(16, 35))
}

light_source {
  <3, 4, -4>
  color rgb 0.75
  fade_distance 20
  fade_power 1
#if (LIGHT >= 1)
  area_light <SOFT, 0, 0>, <0, 0, SOFT>, GRID, GRID
  circular
  orient
#if (LIGHT = 2)
  adaptive 1
#end
#end
}

#include "lc_mesh.inc"
