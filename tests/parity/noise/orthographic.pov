// orthographic.pov - camera { orthographic }: parallel rays, the image 8 x 6
// units from right and up, with look_at (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 4, -8> right 8 * x up 6 * y look_at <0, 0.5, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { checker rgb <0.9, 0.9, 0.8>, rgb <0.2, 0.3, 0.6> } }
sphere { <-1.5, 1, 0.5>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.5, 0, -0.5>, <2.5, 1.5, 1.5> pigment { marble turbulence 0.5 scale 0.7 } }
