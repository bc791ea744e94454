// cone_open.pov - open cones: a funnel seen into, a lampshade (shapes parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
cone { <-1.5, 0.2, 0>, 0.2, <-1.5, 1.8, 0>, 1.1 open pigment { rgb <1, 0.6, 0.2> } }
cone { <1.6, 0.3, 0>, 1.0, <1.9, 1.9, -0.4>, 0.4 open pigment { rgb <0.3, 0.6, 1> } }
