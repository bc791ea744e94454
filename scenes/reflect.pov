// reflect.pov - mirror spheres and a faintly reflective floor.
// Two large mirrors face each other, so rays bounce back and forth until
// max_trace_level stops them: with max_trace_level 4 the deepest images
// in the mirrors turn black (a ray past the limit returns black, not the
// background). The small coloured balls show up in every reflection;
// the floor reflects a little too (reflection 0.15).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 }
#include "colors.inc"

#declare Mirror = finish { ambient 0 diffuse 0.05 reflection 0.9 phong 0.6 phong_size 120 }
#declare Matte  = finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 30 }
#declare Mirror_R = 1.6;

camera {
  location <0, 3, -10>
  look_at  <0, 1.2, 0>
  angle 45
}
background { color rgb <0.3, 0.45, 0.7> }

light_source { <-6, 10, -8> color rgb <1, 1, 1> }
light_source { <8, 6, -4> color rgb <0.35, 0.3, 0.25> }

plane { y, 0
  pigment { color rgb <0.55, 0.5, 0.45> }
  finish { ambient 0.1 diffuse 0.7 reflection 0.15 }
}

// the two facing mirrors
sphere { <-1.75, Mirror_R, 1.5>, Mirror_R pigment { color rgb <0.95, 0.95, 0.95> } finish { Mirror } }
sphere { < 1.75, Mirror_R, 1.5>, Mirror_R pigment { color rgb <0.95, 0.9, 0.8> }   finish { Mirror } }

// small matte balls between and in front of them
sphere { <0, 0.5, -1>, 0.5       pigment { color Red }    finish { Matte } }
sphere { <-0.9, 0.35, -2>, 0.35 pigment { color Yellow } finish { Matte } }
sphere { <1.1, 0.4, -1.6>, 0.4  pigment { color rgb <0.2, 0.8, 0.3> } finish { Matte } }
sphere { <2.7, 0.6, -1.9>, 0.6 pigment { color Blue }   finish { Matte } }
