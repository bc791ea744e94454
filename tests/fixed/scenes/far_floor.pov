// A floor 1000 units under a scene 2 units across: a plane is unbounded,
// so it bounds fixed point's scale but does not set it (it used to shrink
// the scene by 2^-6, leaving the small spheres ~100 steps per radius).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0, 0> angle 50 }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, -1000 pigment { rgb <0.4, 0.5, 0.3> } }
sphere { <0, 0.2, 0>, 0.6 pigment { rgb <1, 0.4, 0.3> } finish { phong 1 phong_size 200 } }
sphere { <0.9, 0.1, 0.3>, 0.05 pigment { rgb 1 } finish { specular 1 roughness 0.002 } }
sphere { <-0.8, 0, -0.2>, 0.02 pigment { rgb <0.2, 0.4, 1> } finish { phong 1 phong_size 300 } }
