// bright_filter.pov - a filter pigment brighter than 1 (pigment x filter =
// 2.7): fixed point refuses it at load (its light through the sphere could
// grow past Q16.16 surface by surface); float renders it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 }
light_source { <1, 2, -3> rgb 1 }
sphere { 0, 1 pigment { rgbf <3, 1, 1, 0.9> } }
