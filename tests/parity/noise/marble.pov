// marble.pov - marble: the default map and triangle wave, with turbulence (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { marble scale 1.5 } }
sphere { <0, 1.2, 0.5>, 1.2 pigment { marble turbulence 0.8 color_map { [0 rgb <0.9, 0.9, 0.85>] [0.8 rgb <0.3, 0.3, 0.35>] [1 rgb <0.1, 0.1, 0.1>] } scale 0.8 } }
