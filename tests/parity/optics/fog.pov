// fog.pov - constant fog (fog_type 1): objects fade into the fog colour by
// distance, e^(-t/D); the sky is the fog's colour (optics parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> color rgb 1 }
background { rgb <0.1, 0.2, 0.5> }
fog { distance 12 color rgb <0.7, 0.75, 0.8> }
plane { y, -1 pigment { checker rgb <1, 1, 1> rgb <0.3, 0.2, 0.1> } }
sphere { <-2, 0.2, 0>, 1.2 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.5 } }
sphere { <1.5, 0.2, 6>, 1.2 pigment { rgb <0.1, 0.7, 0.2> } }
sphere { <4, 0.2, 16>, 1.2 pigment { rgb <0.2, 0.3, 0.9> } finish { reflection 0.3 } }
