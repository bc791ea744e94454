// cylinder.pov - closed cylinders: upright, lying, tilted (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
cylinder { <-2.5, 0, 0>, <-2.5, 2, 0>, 0.6 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
cylinder { <-0.8, 0.5, -1>, <1.2, 0.5, 0.5>, 0.5 pigment { rgb <0.2, 0.5, 1> } }
cylinder { <2, 0, 1>, <3, 2.5, -0.5>, 0.35 pigment { rgb <0.2, 0.9, 0.3> } finish { specular 0.4 } }
