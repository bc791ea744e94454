// the base scene at scale 2^-10 with coordinates exact in Q16.16 there,
// so the parser loses no bits of them; its camera basis is built at parse
// time from vectors of a few hundred raw steps (fixed was 43.6 dB)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = 0.0009765625;
camera { location <0, 2, -6>*S look_at <0, 0.8125, 0>*S }
background { color rgb <0.1, 0.12, 0.2> }
light_source { <-4, 8, -5>*S color rgb <1, 1, 1> }
plane { y, 0 pigment { color rgb <0.8, 0.78, 0.7> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1.1875, 1, 0>*S, 1*S pigment { color rgb <0.85, 0.2, 0.1> } finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 } }
box { <0.375, 0, -0.625>*S, <1.8125, 1.1875, 0.8125>*S pigment { color rgb <0.2, 0.5, 0.9> } finish { ambient 0.1 diffuse 0.6 specular 0.4 roughness 0.02 } }
