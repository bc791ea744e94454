// xform_scaled.pov - transformed objects at any scale (tests/fixed sets S):
// a rotated box, an ellipsoid and a sheared box, the whole scene times S.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = 1;
camera { location <0, 3, -7> * S look_at <0, 0.8, 0> * S }
light_source { <-4, 8, -5> * S rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.68, 0.62> } }
box { -0.8, 0.8 rotate <30, 45, 20> translate <-1.6, 1.2, 0> scale S pigment { rgb <0.9, 0.4, 0.2> } }
sphere { 0, 1 scale <1.2, 0.5, 0.7> rotate z * 25 translate <0.6, 0.9, 0.4> scale S pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.6 } }
box { 0, 1 matrix <1, 0, 0, 0.5, 1, 0, 0, 0, 1, 1.4, 0, -1> scale S pigment { rgb <0.2, 0.5, 0.9> } }
