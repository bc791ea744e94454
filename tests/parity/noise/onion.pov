// onion.pov - onion: concentric spheres (a map that meets itself at the wrap: a pixel
// right on it goes either way in POV-Ray's doubles), frequency and phase (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { onion color_map { [0 rgb <0.2, 0.3, 0.8>] [0.5 rgb 1] [1 rgb <0.2, 0.3, 0.8>] } scale 0.75 translate <0.1, 0, 0.05> } }
sphere { <0, 1.2, 0.5>, 1.2 pigment { onion frequency 3 phase 0.25 color_map { [0 rgb <1, 0.2, 0.1>] [1 rgb <0.1, 0.3, 1>] } } }
