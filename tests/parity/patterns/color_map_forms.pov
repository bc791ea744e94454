// color_map_forms.pov - a #declared color_map used twice, and POV-Ray's
// older entry form [v1 v2 color C1 color C2] (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Warm = colour_map { [0 rgb <1, 0.9, 0.2>] [0.6 rgb <0.9, 0.3, 0.1>] [1 rgb <0.3, 0.05, 0.1>] }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-5, -1, -2>, <5, 0, 6> pigment { gradient z color_map { [0.0 0.4 color rgb <0.2, 0.3, 0.8> color rgb <0.9, 0.9, 0.9>]
                                                          [0.4 1.0 color rgb <0.1, 0.6, 0.2> colour rgb <0.9, 0.9, 0.3>] }
                                          scale 1.5 translate <0, 0, 0.05> } }
sphere { <-1.3, 1, 0>, 1 pigment { gradient y color_map { Warm } translate <0, 0.02, 0> } }
sphere { <1.3, 1, 0>, 1 pigment { gradient x colour_map { Warm } scale 0.7 } }
