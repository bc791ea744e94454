// issue 9: a 2000-unit sky sphere around a small scene gave speckles in
// fixed point (shadow rays from the far sky to the small spheres: the short
// discriminant b^2 - c with b rounded to Q16.16 found false hits).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5> color rgb 1 }
sphere { 0, 2000 pigment { rgb <0.4, 0.6, 0.9> } finish { ambient 0.6 diffuse 0.3 } }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.8 } }
box { <1.5, 0, -0.5>, <2.5, 1, 0.5> pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <-2, 0.5, 0>, 0.5 pigment { rgb 1 } finish { reflection 0.5 } }
