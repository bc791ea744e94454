// mesh_transform.pov - rotate, matrix, transform { } and a non-uniform scale
// on a mesh (each triangle's vertices and normals move), with a checker
// pigment that follows the mesh's translate, scale and rotate (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare Pyramid = transform { rotate <0, 20, 0> scale <1, 1.3, 1> }
mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.5, 0> }
  triangle { <1, 0, -1>, <1, 0, 1>, <0, 1.5, 0> }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 1.5, 0> }
  pigment { checker rgb <1, 0.4, 0.2>, rgb <0.2, 0.3, 0.9> scale 0.25 }
  finish { phong 0.5 }
  rotate <0, 35, 0>
  scale 1.1
  translate <-1.9, 0, 0.3>
}
mesh {
  smooth_triangle { <-1, 0, -1>, <-1, 0.5, -1>, <1, 0, -1>, <1, 0.5, -1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <1, 0, -1>, <1, 0.5, -1>, <1, 0, 1>, <1, 0.5, 1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <1, 0, 1>, <1, 0.5, 1>, <-1, 0, 1>, <-1, 0.5, 1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <-1, 0, 1>, <-1, 0.5, 1>, <-1, 0, -1>, <-1, 0.5, -1>, <0, 1.5, 0>, <0, 1, 0> }
  pigment { rgb <0.3, 0.6, 1> } finish { phong 0.5 }
  transform Pyramid
  matrix <1, 0, 0, 0.25, 1, 0, 0, 0, 1, 1.7, 0, 0>
}
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
  triangle { <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
  pigment { gradient x color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0.6, 0.3>] } }
  scale <1.2, 0.9, 1>
  rotate <-20, 0, 10>
  translate <-0.6, 0.2, -2.2>
}
