// layered_texture.pov - a second texture { } starts from the default texture
// and is laid over the first; opaque, it hides it. A pigment after a texture
// changes that top layer.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.7, 0> angle 50 }
background { color rgb <0.2, 0.3, 0.5> }
light_source { <-4, 8, -6> color rgb <1, 0.95, 0.9> }
plane { y, 0 pigment { rgb <0.55, 0.5, 0.45> } }
sphere { <-1.2, 0.8, 0>, 0.8
  texture { pigment { rgb <0.8, 0.25, 0.2> } finish { phong 0.9 ambient 0.6 } }
  texture { pigment { rgb <0.2, 0.7, 0.3> } } }
sphere { <1.1, 0.6, -0.6>, 0.6
  pigment { rgb 1 } finish { reflection 0.5 }
  texture { finish { specular 0.6 roughness 0.01 } } }
box { <0.2, 0, 0.8>, <1.8, 1.2, 2.0>
  texture { pigment { rgb <0.9, 0.8, 0.3> } finish { diffuse 0.2 } }
  pigment { rgb <0.3, 0.3, 0.9> } }
