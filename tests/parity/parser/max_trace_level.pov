// max_trace_level.pov - two facing mirrors with max_trace_level 300: POV-Ray
// warns and uses its limit, 256 (adc_bailout ends the chain earlier here,
// the weight 0.97^n falls below 1/255 after about 180 bounces).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 300 }
camera { location <0, 1.5, -3.5> look_at <0, 1.2, 0> angle 60 }
background { color rgb <0.2, 0.3, 0.5> }
light_source { <0, 6, -2> color rgb 1 }
plane { y, 0 pigment { rgb <0.55, 0.5, 0.45> } }
plane { x, -2 pigment { rgb 0.02 } finish { ambient 0 diffuse 0.02 reflection 0.97 } }
plane { -x, -2 pigment { rgb 0.02 } finish { ambient 0 diffuse 0.02 reflection 0.97 } }
sphere { <0, 1, 1>, 0.5 pigment { rgb <0.8, 0.25, 0.2> } finish { phong 0.6 } }
