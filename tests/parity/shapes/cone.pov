// cone.pov - closed cones: a frustum, one to a point, one tilted (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
cone { <-2.5, 0, 0>, 0.9, <-2.5, 2, 0>, 0.3 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
cone { <0, 0, 0>, 0.8, <0, 2.2, 0.3>, 0 pigment { rgb <0.2, 0.5, 1> } }
cone { <1.5, 0.6, -1>, 0.2, <3, 1.5, 0.5>, 0.7 pigment { rgb <0.2, 0.9, 0.3> } }
