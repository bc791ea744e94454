// balls_tiny.pov - soft_2x2's three balls with every length times 0.001:
// contact shadows are closer to their caster than POV-Ray's 1e-3 shadow
// tolerance, yet POV-Ray keeps most of them (its last-occluder re-test uses
// 1e-4). tests/parity/run.sh checks it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = 0.001;
camera { location <0, 2.5, -9> * S look_at <0, 1, 0> * S }
background { color rgb <0.05, 0.07, 0.12> }
light_source { <-5, 9, -5> * S color rgb 1 area_light 4 * S * x, 4 * S * z, 2, 2 }
plane  { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } finish { diffuse 0.8 } }
sphere { <-1.9, 1, -3> * S, 1 * S pigment { color rgb <0.85, 0.12, 0.08> } finish { phong 0.8 phong_size 60 } }
sphere { <0.6, 1, 1> * S, 1 * S pigment { color rgb <0.15, 0.7, 0.2> } finish { specular 0.6 roughness 0.02 } }
box    { <2.4, 0, 5> * S, <4.4, 2, 7> * S pigment { color rgb <0.15, 0.3, 0.9> } finish { phong 0.5 } }
