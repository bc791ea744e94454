// checker.pov - checker: two colours on a floor, the defaults (blue, green)
// on a box, one colour on a sphere (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.2, 0.25, 0.3> } }
box { <-2.9, 0, -0.4>, <-1.7, 1.2, 0.8> pigment { checker scale 0.3 } }
sphere { <1.2, 1, 0.5>, 1 pigment { checker rgb <1, 0.4, 0.1> scale 0.25 } finish { phong 0.5 } }
