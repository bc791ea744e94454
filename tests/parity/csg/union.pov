// union.pov - a union of a sphere, a box and a cylinder moved as one, with
// the group's texture on the untextured children (csg parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
union {
    sphere { <0, 1, 0>, 0.8 }
    box { <-0.5, 0, -0.5>, <0.5, 2.2, 0.5> pigment { rgb <0.2, 0.5, 1> } }
    cylinder { <-1.4, 0.3, 0>, <1.4, 0.3, 0>, 0.3 finish { phong 0.6 } }
    pigment { rgb <1, 0.4, 0.2> }
    finish { specular 0.3 }
    rotate <0, 35, 10>
    translate <-1.2, 0, 0.5>
}
union {
    sphere { <0, 0.5, 0>, 0.5 }
    sphere { <0.7, 0.5, 0>, 0.5 pigment { rgb <0.9, 0.9, 0.2> } }
    scale <1, 1.5, 1>
    translate <2, 0, -1>
    pigment { rgb <0.3, 0.9, 0.4> }
}
