// area_illumination.pov - the three balls under the 4x4 area light sampled 8x8
// with area_illumination on: diffuse and highlights are shaded from every
// grid sample (64 small lights), not once from the light's centre. The
// highlights spread into the light's shape. Same geometry as soft_2x2.pov.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

// ---- shared geometry (keep identical in the four "balls" scenes) ----
#declare Cam_Pos    = <0, 2.5, -9>;
#declare Cam_Look   = <0, 1, 0>;
#declare Light_Pos  = <-5, 9, -5>;
#declare Light_Size = 4;                 // edge of the square area light
#declare Near_Pos   = <-1.9, 1, -3>;     // red ball, nearest
#declare Mid_Pos    = <0.6, 1, 1>;       // green ball
#declare Far_Pos    = <3.4, 1, 6>;       // blue ball, farthest
#declare Ball_R     = 1;
#declare Ball_Finish = finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 60 }
#declare Floor_Tex  = texture { pigment { color rgb <0.8, 0.78, 0.72> } finish { ambient 0.1 diffuse 0.8 } }
// ---------------------------------------------------------------------

camera { perspective location Cam_Pos look_at Cam_Look }
background { color rgb <0.05, 0.07, 0.12> }

light_source {
  Light_Pos
  color rgb <1, 1, 1>
  area_light Light_Size * x, Light_Size * z, 8, 8
  area_illumination on     // diffuse and highlights shaded at every sample
}

plane  { y, 0 texture { Floor_Tex } }
sphere { Near_Pos, Ball_R pigment { color rgb <0.85, 0.12, 0.08> } finish { Ball_Finish } }
sphere { Mid_Pos,  Ball_R pigment { color rgb <0.15, 0.7, 0.2> }   finish { Ball_Finish } }
sphere { Far_Pos,  Ball_R pigment { color rgb <0.15, 0.3, 0.9> }   finish { Ball_Finish } }
