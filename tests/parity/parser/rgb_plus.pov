// rgb_plus.pov - rgb takes the whole expression after it: rgb <...> + 0.1 is
// an opaque colour 0.1 brighter (not a filter/transmit of 0.1).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.7, 0> angle 50 }
background { color rgb <0.1, 0.2, 0.4> + 0.1 }
light_source { <-4, 8, -6> color rgb 0.9 + 0.1 }
plane { y, 0 pigment { rgb <0.45, 0.4, 0.35> + 0.1 } }
sphere { <-1.2, 0.8, 0>, 0.8 pigment { rgb <0.7, 0.15, 0.1> + 0.1 } finish { phong 0.6 } }
sphere { <1.1, 0.6, -0.6>, 0.6 pigment { color rgb <0.3, 0.55, 0.9> - 0.1 } }
box { <0.2, 0, 0.8>, <1.8, 1.2, 2.0> pigment { rgb 0.5 * <0.9, 0.8, 0.3> + 0.2 } }
