// wood.pov - wood: rings, the default map, turbulence vector (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { wood scale 0.5 rotate <90, 0, 0> } }
sphere { <0, 1.2, 0.5>, 1.2 pigment { wood turbulence <0.1, 0.2, 0> color_map { [0 rgb <0.7, 0.4, 0.2>] [1 rgb <0.3, 0.15, 0.05>] } scale 0.2 } }
