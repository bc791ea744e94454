// point_lights.pov - several point lights: red, green and blue lights give
// overlapping coloured shadows; a dim shadowless fill light (no shadows, no
// highlights); a warm light low over the floor with fade_distance 2 and
// fade_power 2 (POV-Ray: brightness x 2 / (1 + (d/2)^2)), making a pool of
// light that dies away; a dimmed global ambient_light; and a small magenta
// ball marked no_shadow (it casts no shadow on the floor).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.6, 0.6, 0.7> }
#include "colors.inc"

#declare Key = 0.7;
#declare Ball_Finish = finish { ambient 0.15 diffuse 0.7 phong 0.5 phong_size 40 specular 0.3 roughness 0.03 }
#declare White_Tex = texture { pigment { color rgb <0.9, 0.9, 0.9> } finish { Ball_Finish } }

camera {
  location <0, 5, -8>
  look_at  <0, 0.8, 0>
  sky <0.08, 1, 0>          // a slight roll
  angle 55
}
background { color rgb <0, 0, 0> }

light_source { <-4, 6, -3> color rgb <Key, 0, 0> }
light_source { < 0, 7, -4> color rgb <0, Key, 0> }
light_source { < 4, 6, -3> color rgb <0, 0, Key> }
light_source { <0, 10, -10> color rgb <0.25, 0.25, 0.25> shadowless }
light_source { <2.8, 0.8, 1.2> color rgb <1.2, 0.9, 0.45> fade_distance 2 fade_power 2 }

plane  { y, 0 pigment { color White } finish { ambient 0.1 diffuse 0.8 } }
sphere { <0, 1, 0>, 1 texture { White_Tex } }
sphere { <-2.2, 0.5, -1.2>, 0.5 pigment { color Cyan } finish { Ball_Finish } }
box    { <1.4, 0, -1.9>, <2.2, 0.8, -1.1> pigment { color rgb <0.9, 0.9, 0.6> } finish { Ball_Finish } }
sphere { <2.8, 0.3, 2.4>, 0.3 pigment { color Magenta } finish { Ball_Finish } no_shadow }
