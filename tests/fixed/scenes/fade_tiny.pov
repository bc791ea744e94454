// issue 9: signed overflow (UBSan) in the fade factor. fade_distance 0.001
// makes d / fade_distance reach 10^4 and its square 10^8 (POV-Ray's fade is
// 2 / (1 + (d / fade_distance)^fade_power)): valid and representable, so
// fixed point must render it, close to float.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> }
light_source { <-3, 6, -4> color rgb 400 fade_distance 0.001 fade_power 2 }
light_source { <3, 6, -4> color rgb 1.5 fade_distance 3 fade_power 1 }
light_source { <0, 2, -1> color rgb 2 fade_distance 0.5 fade_power 0.5 }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.8> } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.4, 0.3> } finish { phong 1 } }
sphere { <2.5, 1, 1>, 1 pigment { rgb 0.5 } }
