// shadow_area.pov - a coloured soft shadow: a filter box under a 5x5 area
// light casts a tinted penumbra on the floor; an opaque ball beside it
// (optics parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6> look_at <0, 0, 0.5> }
light_source { <0, 6, -1> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.9> } }
box { <-1.8, 0.8, -0.5>, <-0.2, 1.2, 1.1> pigment { rgbf <0.2, 0.9, 0.3, 0.8> } }
sphere { <1.2, 0.7, 0.4>, 0.7 pigment { rgb <0.8, 0.3, 0.2> } }
