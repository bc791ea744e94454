// issue 9: every value <= 16383, but the light's centre plus both axes
// (16000 + 16000 + 16000) overflowed the load-time scaling: the scene was
// scaled up for its small objects and the light shifted out of range: it
// vanished in fixed point (12 dB from float). The light's reach now sets
// the scale (src/normalize.c).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 2, 0> }
light_source { <-16000, 16000, -9000> color rgb 1 area_light <16000, 0, 0>, <0, 0, 16000>, 4, 4 }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.8> } }
sphere { <0, 2.5, 0>, 2.5 pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
box { <3, 0, -1>, <5, 2, 1> pigment { rgb <0.3, 0.8, 0.4> } }
