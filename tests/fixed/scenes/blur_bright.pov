// issue 9: the per-pixel sum of 4000 focal-blur samples of a bright light
// left Q16.16 (4000 x 10 > 32767): black blotches, 9 dB from float.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> aperture 0.4 blur_samples 4000 focal_point <0, 1, 0> }
light_source { <-3, 6, -4> color rgb 12 }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.8> } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.4, 0.3> } finish { phong 1 } }
sphere { <1.6, 0.5, 1.5>, 0.5 pigment { rgb 0.7 } }
