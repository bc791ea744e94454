// object_mods.pov - object { } of a declared union with no_shadow, hollow,
// inverse (no change for opaque objects), scale <x,y,z> and matrix; a
// declared mesh copied (csg parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare Pair = union {
    sphere { <-0.4, 0.5, 0>, 0.5 }
    box { <0, 0, -0.4>, <0.8, 0.8, 0.4> }
    finish { phong 0.5 }
}
object { Pair pigment { rgb <1, 0.5, 0.2> } translate <-2, 0, 0> }
object { Pair pigment { rgb <0.4, 0.6, 1> } scale <1, 1.8, 0.7> translate <0, 0, 0> no_shadow hollow }
object { Pair inverse matrix <1, 0, 0, 0.4, 1, 0, 0, 0, 1, 2, 0, 0> pigment { rgb <0.5, 1, 0.5> } }
#declare Tent = mesh {
    triangle { <-0.5, 0, 0>, <0.5, 0, 0>, <0, 0.9, 0.2> }
    triangle { <-0.5, 0, 0.4>, <0.5, 0, 0.4>, <0, 0.9, 0.2> }
    pigment { rgb <0.9, 0.9, 0.3> }
}
object { Tent translate <-1, 0, -2> }
object { Tent scale 0.8 translate <1, 0, -2> pigment { rgb <1, 0.3, 0.8> } }
