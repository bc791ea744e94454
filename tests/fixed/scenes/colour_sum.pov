// issue 9: signed overflow (UBSan) in the sum of a light's colour
// components: an adaptive area light of rgb 12000 (its |R|+|G|+|B| decides
// whether corners that differ are subdivided) sums to 36000 > 32767. It
// only meets surfaces without diffuse or highlights (or the colour bound
// would rightly refuse the scene): valid and representable, so fixed point
// must render it, close to float.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> }
light_source { <0, 8, 2> color rgb 12000 area_light <1, 0, 0>, <0, 0, 1>, 5, 5 adaptive 1 }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.8> } finish { ambient 0.3 diffuse 0 } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.4, 0.3> } finish { ambient 0.7 diffuse 0 } }
