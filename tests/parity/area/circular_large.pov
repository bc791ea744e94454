// circular_large.pov - a large circular area light (8 units across, 9x9 samples) close to the boxes
#version 3.7;
global_settings { assumed_gamma 1.0 }

// Boxes and a floor only: every face sees either the whole light or none of
// it, so no sample lies below a lit face's plane (issue 8 point 1 stays out
// of this comparison).
camera { location <0, 4.5, -9> look_at <0, 0.8, 0> }
background { color rgb <0.05, 0.07, 0.12> }

light_source {
  <-8, 7, -8>
  color rgb <1, 1, 1>
  area_light 8 * x, 8 * z, 9, 9
  circular
}

plane { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } finish { ambient 0.1 diffuse 0.8 } }
box { <-2.5, 0, -0.5>, <-1, 1.5, 1>
      pigment { color rgb <0.85, 0.12, 0.08> } finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 20 } }
box { <0.5, 0, -1>, <2.2, 0.8, 0.5>
      pigment { color rgb <0.15, 0.7, 0.2> } finish { ambient 0.1 diffuse 0.6 specular 0.6 roughness 0.05 } }
box { <2.6, 0, 2>, <3.4, 2.4, 2.8>
      pigment { color rgb <0.15, 0.3, 0.9> } finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 8 } }
