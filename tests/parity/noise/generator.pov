// generator.pov - noise_generator 1 (global and per pattern) on bozo and marble (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
global_settings { noise_generator 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { bozo scale 0.7 } }
sphere { <0, 1.2, 0.5>, 1.2 pigment { marble turbulence 0.5 noise_generator 2 scale 0.8 } }
