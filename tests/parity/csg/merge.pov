// merge.pov - merge of overlapping opaque solids: the same picture as a
// union (its internal surfaces are inside the other child), no_shadow on
// the group (csg parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
merge {
    sphere { <-0.4, 1, 0>, 0.9 }
    sphere { <0.4, 1, 0>, 0.9 }
    cone { <0, 0, 0>, 1.2, <0, 2.5, 0>, 0 }
    pigment { rgb <0.8, 0.3, 0.9> }
    finish { phong 0.4 }
    translate <-1.5, 0, 0>
}
merge {
    box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
    sphere { <0, 1.2, 0>, 0.6 }
    pigment { rgb <0.2, 0.8, 0.8> }
    rotate y * 30
    translate <1.8, 0, 0>
    no_shadow
}
