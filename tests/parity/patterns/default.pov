// default.pov - #default { finish { } pigment { } }: what later objects,
// textures and #declared finishes start from (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { finish { ambient 0.3 diffuse 0.5 phong 0.6 } }
#default { pigment { checker rgb 1, rgb <0.2, 0.3, 0.6> scale 0.5 } }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-5, -1, -2>, <5, 0, 6> }
sphere { <-1.3, 1, 0>, 1 pigment { rgb <0.9, 0.5, 0.1> } }
#declare F = finish { diffuse 0.9 }
sphere { <1.3, 1, 0>, 1 finish { F } }
box { <-0.4, 0, -1.5>, <0.4, 0.8, -0.7> texture { finish { phong 0 } } }
