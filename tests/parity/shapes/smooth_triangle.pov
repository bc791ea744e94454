// smooth_triangle.pov - smooth_triangle: vertex normals (not unit) interpolated
// across the face, so the highlight moves as on a curved surface (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
smooth_triangle { <-3, 0, 0>, <-1, 1, -1>, <-0.5, 0, 0.5>, <1, 1, -2>, <-1.8, 2.5, 0>, <0, 2, -1>
  pigment { rgb <1, 0.3, 0.2> } finish { phong 0.8 phong_size 20 } }
smooth_triangle { <0, 0.3, -1>, <-0.5, 0.2, -1>, <2.5, 0.5, 0>, <0.6, 0.4, -1>, <0.8, 2.5, 0.5>, <0, 1, -0.5>
  pigment { rgb <0.2, 0.5, 1> } finish { specular 0.6 } }
