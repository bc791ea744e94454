// triangle.pov - triangles upright, tilted and lying, one casting a shadow
// on another (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
triangle { <-3, 0, 0>, <-1, 0, 0.5>, <-2, 2.5, 0> pigment { rgb <1, 0.3, 0.2> } }
triangle { <-0.5, 0.3, -1>, <1.5, 1.8, 0.5>, <0.2, 2.2, 1> pigment { rgb <0.2, 0.5, 1> } finish { phong 0.6 } }
triangle { <1, 0.01, -2>, <3, 0.01, -1>, <2.2, 0.01, 1> pigment { rgb <0.2, 0.9, 0.3> } }
