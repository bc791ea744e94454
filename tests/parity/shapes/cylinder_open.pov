// cylinder_open.pov - open tubes: the inside seen through the open end,
// lit and shadowed by its own wall (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
cylinder { <-1.8, 0, 0>, <-1.8, 1.6, 0>, 0.9 open pigment { rgb <1, 0.6, 0.2> } }
cylinder { <0.3, 0.7, -1.5>, <2.6, 1.2, 0.8>, 0.6 open pigment { rgb <0.3, 0.6, 1> } }
