// area_circular.pov - a round area light: `circular` maps the 8x8 sample
// grid onto a disc, and `orient` turns that disc to face each shaded point,
// so the penumbra is the same width in every direction. The light sits low
// to the side, where an un-oriented flat rectangle would look thin.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

#declare Light_Pos = <-7, 4, 1>;
#declare Disc      = 3;                  // orient needs equal axes and n1 = n2
#declare Ball_Finish = finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }

camera { location <0, 3, -8> look_at <0, 0.8, 0> }
background { color rgb <0.04, 0.04, 0.06> }

light_source {
  Light_Pos
  color rgb <1, 1, 1>
  area_light Disc * x, Disc * y, 8, 8
  circular
  orient
}

plane  { y, 0 pigment { color rgb <0.8, 0.8, 0.8> } }
sphere { <-1.5, 1, 0>, 1 pigment { color SkyBlue } finish { Ball_Finish } }
box    { <0.6, 0, -0.6>, <1.6, 1.6, 0.4> pigment { color Brass } finish { Ball_Finish } }
sphere { <3, 0.5, 1>, 0.5 pigment { color NeonPink } finish { Ball_Finish } }
