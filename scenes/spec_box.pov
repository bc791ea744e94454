// spec_box.pov - Blinn highlights (specular + roughness) and brilliance on
// boxes, coloured by named colours from colors.inc, placed with translate
// and uniform scale. A light close in front puts visible highlights on the
// flat faces; a row of small spheres shows roughness 0.2, 0.04, 0.005 and a
// high brilliance (diffuse light that falls off fast toward the terminator).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

#declare Cube_Lo    = <-0.5, 0, -0.5>;   // a unit cube standing on y = 0
#declare Cube_Hi    = <0.5, 1, 0.5>;
#declare Gold_Col   = color Gold;
#declare Floor_Pig  = pigment { color VLightGrey }
#declare Rough_Fin  = finish { ambient 0.1 diffuse 0.6 specular 0.6 roughness 0.2 }
#declare Mid_Fin    = finish { ambient 0.1 diffuse 0.6 specular 0.8 roughness 0.04 }
#declare Glossy_Fin = finish { ambient 0.1 diffuse 0.6 specular 0.9 roughness 0.005 }
#declare Brill_Fin  = finish { ambient 0.1 diffuse 0.9 brilliance 5 specular 0.5 roughness 0.02 }
#declare Box_Tex    = texture { pigment { color SteelBlue } finish { Glossy_Fin } }
#declare Ball_R     = 0.35;

camera {
  location <0.5, 4.5, -7.5>
  look_at  <0.3, 0.5, 0>
  right 4/3 * x
  up y
}
background { color MidnightBlue }

light_source { <-4, 7, -6>   color White }
light_source { <0.5, 1.8, -3.5> color rgb <0.5, 0.45, 0.4> }   // close, low: face highlights

plane { y, 0 pigment { Floor_Pig } finish { ambient 0.15 diffuse 0.6 specular 0.2 roughness 0.1 } }

box { Cube_Lo, Cube_Hi scale 1.6 translate <-2.6, 0, 0.6>
      pigment { color Firebrick } finish { Rough_Fin } }
box { Cube_Lo, Cube_Hi scale 1.4 translate <-0.6, 0, 0.2>
      texture { Box_Tex } }
box { <1, 0, -0.4>, <2.2, 1.1, 0.8>
      pigment { color Gold_Col } finish { Brill_Fin } }
// translate, then scale: the cube ends up centred at <1.4, 0, 3.2>, 2 units wide
box { Cube_Lo, Cube_Hi translate <0.7, 0, 1.6> scale 2
      pigment { color ForestGreen } finish { Mid_Fin } }
// a flat slab given with its corners in the "wrong" order (sorted at parse)
box { <3.7, 0.3, -0.6>, <2.6, 0, 0.6>
      pigment { color Orange } finish { specular 0.5 roughness 0.05 } }

// the row of spheres: roughness 0.2, 0.04, 0.005, then brilliance 5
sphere { <-1.8, Ball_R, -2>, Ball_R pigment { color Red }    finish { Rough_Fin } }
sphere { <-0.6, Ball_R, -2>, Ball_R pigment { color Red }    finish { Mid_Fin } }
sphere { < 0.6, Ball_R, -2>, Ball_R pigment { color Red }    finish { Glossy_Fin } }
sphere { < 1.8, Ball_R, -2>, Ball_R pigment { color Yellow } finish { Brill_Fin } }
