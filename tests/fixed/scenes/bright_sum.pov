// issue 9: the shading sum - three lights of rgb 3000 on a white phong
// surface sum past Q16.16 (32767) before the output clamps them. Fixed point
// cannot represent that sum: it must refuse the scene at load, naming the
// surface (line 11); float renders it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <-3, 8, -4> color rgb 3000 }
light_source { <3, 8, -4> color rgb 3000 }
light_source { <0, 8, 4> color rgb 3000 }
sphere { <0, 1, 0>, 1 pigment { rgb 1 } finish { phong 1 } }
