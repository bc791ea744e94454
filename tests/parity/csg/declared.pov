// declared.pov - #declare'd objects used many times: object { NAME } with
// transforms and textures on top (a textured sphere's pigment replaced,
// its finish kept; an untextured union's children take the copy's
// texture), object { sphere { } }, #local in a macro (csg parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -8> look_at <0, 0.6, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare Ball = sphere { <0, 0.45, 0>, 0.45 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.8 } }
#declare Post = union {
    cylinder { 0, <0, 1.4, 0>, 0.15 }
    object { Ball scale 0.6 translate <0, 1.2, 0> }
    box { <-0.3, 0, -0.3>, <0.3, 0.1, 0.3> }
}
#declare I = 0;
#while (I < 5)
    object { Ball translate <-2 + I, 0, -1> }
    object { Post rotate z * (I * 8) translate <-2 + I, 0, 1> pigment { rgb <0.2, 0.4 + I * 0.1, 1> } }
    #declare I = I + 1;
#end
object { Ball pigment { rgb <0.2, 1, 0.3> } translate <2.8, 0, -1.5> }
object { sphere { 0, 0.3 } texture { pigment { rgb <1, 1, 0.2> } } translate <2.8, 0.3, 0.5> }
#macro Stack(P)
    #local Cube = box { -0.25, 0.25 pigment { rgb <0.8, 0.5, 1> } };
    object { Cube translate P + <0, 0.25, 0> }
    object { Cube rotate y * 45 translate P + <0, 0.75, 0> }
#end
Stack(<-3, 0, 0.2>)
