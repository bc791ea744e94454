// fog_filter.pov - a fog with filter and transmit: filter tints what is seen
// through it, transmit is the least that passes; with a transparent ball
// (no fog inside it) (optics parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> color rgb 1 }
background { rgb <0.6, 0.6, 0.6> }
fog { distance 10 color rgbft <0.3, 0.5, 0.2, 0.6, 0.2> fog_type 1 }
plane { y, -1 pigment { checker rgb <1, 1, 1> rgb <0.3, 0.2, 0.1> } }
sphere { <-1.5, 0.2, 1>, 1.2 pigment { rgbt <0.9, 0.9, 0.9, 0.7> } }
sphere { <2, 0.2, 8>, 1.2 pigment { rgb <0.9, 0.3, 0.6> } }
