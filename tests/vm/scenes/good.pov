// good.pov - check-vm's scene: small, quick under TCG, with smooth
// gradients (to exercise the 16-bit dither) and hard edges.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> angle 50 }
background { color rgb <0.1, 0.2, 0.4> }
light_source { <-3, 5, -4> color rgb <1, 1, 1> }
plane  { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } finish { ambient 0.1 diffuse 0.8 } }
sphere { <0, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 30 } }
sphere { <1.3, 0.35, -0.6>, 0.35 pigment { color rgb <0.2, 0.8, 0.3> } finish { ambient 0.1 diffuse 0.8 } }
