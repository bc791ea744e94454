// filter.pov - a filter sphere in front of a checker floor: the floor seen
// through it is tinted by the sphere's colour (twice: entering, leaving),
// its shadow is coloured (optics parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> }
light_source { <3, 7, -4> color rgb 1 }
plane { y, -1 pigment { checker rgb <1, 1, 1> rgb <0.2, 0.3, 0.8> } }
sphere { <0, 0.3, 0>, 1.2 pigment { rgbf <1, 0.4, 0.2, 0.7> } finish { phong 0.6 } }
