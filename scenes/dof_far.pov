// dof_far.pov - focal blur focused on the farthest (blue) ball: the red and
// green balls in front of it are out of focus. 4x4 area light, 24 blur samples.
// Same geometry as soft_2x2.pov, soft_16x16.pov and dof_near.pov.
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

// Focal blur: the lens diameter is Aperture/2 world units in POV-Ray 3.7.
#declare Aperture = 1.5;
camera {
  perspective
  location Cam_Pos
  look_at Cam_Look
  aperture Aperture
  focal_point Far_Pos
  blur_samples 24       // default confidence 0.9 and variance 1/10000
}
background { color rgb <0.05, 0.07, 0.12> }

light_source {
  Light_Pos
  color rgb <1, 1, 1>
  area_light Light_Size * x, Light_Size * z, 4, 4
}

plane  { y, 0 texture { Floor_Tex } }
sphere { Near_Pos, Ball_R pigment { color rgb <0.85, 0.12, 0.08> } finish { Ball_Finish } }
sphere { Mid_Pos,  Ball_R pigment { color rgb <0.15, 0.7, 0.2> }   finish { Ball_Finish } }
sphere { Far_Pos,  Ball_R pigment { color rgb <0.15, 0.3, 0.9> }   finish { Ball_Finish } }
