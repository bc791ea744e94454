// adaptive_17.pov - a 17x17 area light sampled adaptively (adaptive 1):
// POV-Ray traces the grid corners, splits into quadrants at least once
// (level 1) and recurses further only where neighbouring corner samples
// disagree, so fully lit and umbra points cost few rays while penumbrae get
// the fine grid. A thin post and a slim bar test occluders smaller than the
// coarse corner spacing, which adaptive sampling can partly miss.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

#declare Light_Pos  = <-3, 8, -4>;
#declare Light_Size = 5;
#declare Ball_Finish = finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 50 }

camera { location <1, 3.5, -9> look_at <0.5, 0.9, 0> }
background { color rgb <0.02, 0.02, 0.04> }

light_source {
  Light_Pos
  color rgb <1, 0.97, 0.92>
  area_light Light_Size * x, Light_Size * z, 17, 17
  adaptive 1
}

plane  { y, 0 pigment { color rgb <0.75, 0.75, 0.75> } finish { ambient 0.08 diffuse 0.8 } }
sphere { <-1.5, 1.1, 0>, 1.1 pigment { color rgb <0.9, 0.55, 0.1> } finish { Ball_Finish } }
sphere { <1.4, 0.6, -1.6>, 0.6 pigment { color rgb <0.3, 0.4, 0.95> } finish { Ball_Finish } }
// a thin post and a slim bar on two little blocks
box { <2.4, 0, 1.0>, <2.5, 2.6, 1.1> pigment { color rgb <0.9, 0.9, 0.85> } }
box { <-0.3, 0, 1.5>, <-0.1, 1.2, 1.7> pigment { color Gray50 } }
box { <1.5, 0, 1.5>, <1.7, 1.2, 1.7>   pigment { color Gray50 } }
box { <-0.3, 1.2, 1.55>, <1.7, 1.27, 1.65> pigment { color rgb <0.8, 0.2, 0.2> } }
