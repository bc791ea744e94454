// A scene 0.07 units across lit by an area light reaching 48000: no single
// Q16.16 scale holds both (the objects would keep a few bits). Fixed point
// refuses it at load, naming the light (line 6); float renders it.
#version 3.7;
camera { location <0, 0.03, -0.07> look_at <0, 0.02, 0> }
light_source { <-16000, 16000, -9000> color rgb 1 area_light <16000, 0, 0>, <0, 0, 16000>, 4, 4 }
plane { y, 0 pigment { rgb <0.9, 0.9, 0.8> } }
sphere { <0, 0.025, 0>, 0.025 pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
