// two facing mirror planes (x = +-3, reflection 0.85), max_trace_level 20:
// grazing chains near the corridor's vanishing point run thousands of units
// (tests/parity/gen.py's refl_chain_mtl_20; fixed was 36.4 dB from float)
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 }

camera { location <0.5, 1.5, -5> look_at <-3, 1, 1> angle 70 }
background { color rgb <0.1, 0.12, 0.2> }
light_source { <-4, 8, -5> color rgb <1, 1, 1> }
plane { y, 0 pigment { color rgb <0.8, 0.78, 0.7> } finish { ambient 0.1 diffuse 0.7 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <0.85, 0.2, 0.1> } finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }  }
box { <0.4, 0, -0.6>, <1.8, 1.2, 0.8> pigment { color rgb <0.2, 0.5, 0.9> } finish { ambient 0.1 diffuse 0.6 specular 0.4 roughness 0.02 }  }

plane { x, -3 pigment { color rgb <0.9, 0.9, 0.9> } finish { ambient 0.05 diffuse 0.1 reflection 0.85 } }
plane { -x, -3 pigment { color rgb <0.9, 0.9, 0.9> } finish { ambient 0.05 diffuse 0.1 reflection 0.85 } }

