// issue 9: the reflection sum - two facing mirrors, 64 levels, bright
// lights: each level adds to the running total. Renders (the bound proved
// at load holds) and agrees with float.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 64 adc_bailout 0.0001 }
camera { location <0, 1, -3> look_at <0.3, 1, 0> }
light_source { <0, 3, -1> color rgb 8 }
light_source { <1, 2, 1> color rgb 6 }
plane { z, 2 pigment { rgb 0.2 } finish { reflection 0.97 ambient 0.1 diffuse 0.3 } }
plane { z, -4 pigment { rgb 0.2 } finish { reflection 0.97 ambient 0.1 diffuse 0.3 } }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.6> } }
sphere { <0.5, 1, 0>, 0.5 pigment { rgb <1, 0.3, 0.2> } finish { phong 1 } }
