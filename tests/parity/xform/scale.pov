// scale.pov - non-uniform scale <x,y,z>: an ellipsoid, a flattened sphere
// turned after scaling, a box scaled then rotated, negative scale (xform parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5> rgb 1 }
light_source { <5, 4, -3> rgb 0.4 }
plane { y, 0 pigment { rgb <0.7, 0.68, 0.62> } }
sphere { 0, 1 scale <1.4, 0.6, 0.8> translate <-1.8, 0.6, 0> pigment { rgb <0.9, 0.3, 0.3> } finish { phong 0.8 } }
sphere { 0, 1 scale <0.3, 1, 1> rotate <0, 30, 20> translate <0.3, 1.1, 0.5> pigment { rgb <0.3, 0.9, 0.3> } finish { specular 0.6 } }
box { -1, 1 scale <0.6, 0.3, 0.4> rotate <0, -25, 0> translate <2, 0.3, -0.5> pigment { rgb <0.3, 0.4, 0.9> } }
box { <0, 0, 0>, <1, 1, 1> scale <-0.5, 1.2, 0.5> translate <1.6, 0, 1.5> pigment { rgb <0.9, 0.8, 0.2> } }
