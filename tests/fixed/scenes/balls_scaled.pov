// balls_scaled.pov - soft_2x2's three balls with every length times S.
// tests/fixed/run.sh renders it with S = 1, 100 and 0.01: fixed point must
// stay within 35 dB of float at every scale (Q16.16 squares overflow past
// 181 and tiny radii vanish without the load-time normalisation).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = 1;
camera { location <0, 2.5, -9> * S look_at <0, 1, 0> * S }
background { color rgb <0.05, 0.07, 0.12> }
light_source { <-5, 9, -5> * S color rgb 1 area_light 4 * S * x, 4 * S * z, 2, 2 }
plane  { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } finish { diffuse 0.8 } }
sphere { <-1.9, 1, -3> * S, 1 * S pigment { color rgb <0.85, 0.12, 0.08> } finish { phong 0.8 phong_size 60 } }
sphere { <0.6, 1, 1> * S, 1 * S pigment { color rgb <0.15, 0.7, 0.2> } finish { specular 0.6 roughness 0.02 } }
box    { <2.4, 0, 5> * S, <4.4, 2, 7> * S pigment { color rgb <0.15, 0.3, 0.9> } finish { phong 0.5 } }
