// sky_sphere.pov - a sky_sphere with gradient y and a color_map: rays that
// miss everything, the reflected ones too, take its colour in their
// direction; the background is not used (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1.5, 0> }
light_source { <-4, 8, -5> rgb 1 }
background { rgb <1, 0, 1> }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.8, 0.7>] [0.3 rgb <0.3, 0.5, 0.9>] [1 rgb <0.05, 0.1, 0.4>] } } }
sphere { <-1.3, 1, 0>, 1 pigment { rgb 0.2 } finish { reflection 0.8 } }
box { <0.5, 0, -0.5>, <2.5, 2, 1.5> pigment { rgb <0.8, 0.3, 0.2> } }
