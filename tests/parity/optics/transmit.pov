// transmit.pov - transmit passes light untinted; filter and transmit mixed
// (color ... filter F transmit T), colors.inc's Clear (optics parity).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> }
light_source { <-3, 7, -5> color rgb 1 }
plane { y, -1 pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.6, 0.1, 0.1> } }
sphere { <-1.6, 0, 0>, 0.9 pigment { rgbt <0.2, 1, 0.3, 0.5> } finish { specular 0.4 } }
sphere { <0.6, 0, 0.3>, 0.9 pigment { color red 1 green 1 blue 0 filter 0.4 transmit 0.3 } }
box { <1.8, -0.9, -1.2>, <2.6, 0.5, -0.4> pigment { Clear } }
box { <1.9, -0.8, 0.6>, <2.7, 0.8, 1.4> pigment { rgbft <0.3, 0.5, 1, 0.5, 0.2> } }
