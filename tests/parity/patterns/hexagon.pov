// hexagon.pov - hexagon on a floor with three colours, and its defaults
// (blue, green, red) scaled on a wall (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 pigment { hexagon rgb <0.9, 0.8, 0.6>, rgb <0.3, 0.5, 0.7>, rgb <0.2, 0.2, 0.25> scale 0.7 } }
plane { z, 3 pigment { hexagon scale 0.4 } }
