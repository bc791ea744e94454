// modifiers.pov - scale <v>, rotate (x, then y, then z) and translate inside
// a pigment, frequency and phase on gradient, and an object's translate and
// scale moving the pigment given before them (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 scale <2, 1, 0.5> rotate <0, 30, 0> translate <0.3, 0, 0> } }
sphere { <-2.2, 1, 0>, 1 pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <1, 1, 0>] }
                                   frequency 3 phase 0.25 rotate <0, 0, 45> } }
sphere { <0, 0, 0>, 1 pigment { checker rgb <0.1, 0.6, 0.2>, rgb 1 scale 0.4 rotate <40, 20, 10> }
         scale 0.9 translate <0.3, 1, 0.2> }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> pigment { hexagon scale 0.2 } scale 1.5 translate <2.4, 0.75, 0> }
