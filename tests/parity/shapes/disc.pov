// disc.pov - disc { centre, normal, radius [, hole] }: a flat ring standing up,
// a tilted full disc, one lying on the floor with a hole (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
disc { <-2, 1.3, 0>, <0, 0, -1>, 1.1, 0.5 pigment { rgb <1, 0.3, 0.2> } }
disc { <1.2, 1.2, 0.5>, <1, 1, -2>, 1.2 pigment { rgb <0.2, 0.5, 1> } finish { phong 0.6 } }
disc { <0, 0.01, -1.8>, y, 0.9, 0.4 pigment { rgb <0.2, 0.9, 0.3> } }
