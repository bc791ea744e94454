// area_close.pov - soft_2x2's balls under a large area light close above
// them (6 x 6 units, a 6 x 6 grid): near every terminator some samples lie
// below the lit surface's tangent plane, and POV-Ray shadows them (the
// shadow ray enters the object itself). tests/parity/run.sh checks it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -9> look_at <0, 1, 0> }
background { color rgb <0.05, 0.07, 0.12> }
light_source { <-1.5, 3.5, -2> color rgb 1 area_light 6 * x, 6 * z, 6, 6 }
plane  { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } finish { diffuse 0.8 } }
sphere { <-1.9, 1, -3>, 1 pigment { color rgb <0.85, 0.12, 0.08> } finish { phong 0.8 phong_size 60 } }
sphere { <0.6, 1, 1>, 1 pigment { color rgb <0.15, 0.7, 0.2> } finish { specular 0.6 roughness 0.02 } }
box    { <2.4, 0, 5>, <4.4, 2, 7> pigment { color rgb <0.15, 0.3, 0.9> } finish { phong 0.5 } }
