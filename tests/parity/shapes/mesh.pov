// mesh.pov - mesh { triangle smooth_triangle ... }: a faceted pyramid and a
// smooth-shaded one, texture, translate and scale on the mesh (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.5, 0> }
  triangle { <1, 0, -1>, <1, 0, 1>, <0, 1.5, 0> }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 1.5, 0> }
  inside_vector y
  pigment { rgb <1, 0.4, 0.2> } finish { phong 0.5 }
  translate <-1.8, 0, 0>
}
mesh {
  smooth_triangle { <-1, 0, -1>, <-1, 0.5, -1>, <1, 0, -1>, <1, 0.5, -1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <1, 0, -1>, <1, 0.5, -1>, <1, 0, 1>, <1, 0.5, 1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <1, 0, 1>, <1, 0.5, 1>, <-1, 0, 1>, <-1, 0.5, 1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <-1, 0, 1>, <-1, 0.5, 1>, <-1, 0, -1>, <-1, 0.5, -1>, <0, 1.5, 0>, <0, 1, 0> }
  pigment { rgb <0.3, 0.6, 1> } finish { phong 0.5 }
  scale 1.2 translate <1.6, 0, 0>
}
