// gradient.pov - gradient with a color_map (interpolation, repeated values,
// values past the ends), the default gray map, a slanted vector (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { gradient x color_map { [0.2 rgb <1, 0.2, 0.1>] [0.6 rgb <0.1, 0.3, 1>]
                                           [0.9 rgb <0.1, 0.8, 0.2>] } scale 2 translate <0.1, 0, 0> } }
box { <-3, 0, 0>, <-1.5, 2.5, 1.5> pigment { gradient y color_map { [0.3 rgb <1, 0.2, 0.1>] [0.5 rgb <0.1, 0.3, 1>]
                                           [0.5 rgb <1, 1, 0.2>] } scale 0.5 } }
box { <-1, 0, 2>, <1, 0.5, 3> pigment { gradient y } }
sphere { <1.3, 1.2, 0.5>, 1.2 pigment { gradient <1, 2, 0> color_map { [0 rgb 1] [1 rgb <0.8, 0.1, 0.5>] } } }
