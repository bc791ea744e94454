// spotted.pov - spotted (the gray map) and with a color_map (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { spotted scale 0.5 } }
sphere { <0, 1.2, 0.5>, 1.2 pigment { spotted color_map { [0.3 rgb <0.9, 0.8, 0.2>] [0.7 rgb <0.2, 0.1, 0.6>] } scale 0.3 translate <1, 2, 3> } }
