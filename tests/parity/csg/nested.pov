// nested.pov - unions in unions: an inner union's texture stays on its
// children, an untextured inner union takes the outer one's; transforms at
// every level (csg parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
union {
    union {
        sphere { <0, 0.5, 0>, 0.5 }
        sphere { <0, 1.3, 0>, 0.35 }
        pigment { rgb <1, 1, 1> }
        translate -1.5 * x
    }
    union {
        box { <-0.4, 0, -0.4>, <0.4, 0.8, 0.4> }
        union {
            cylinder { <0, 0.8, 0>, <0, 1.6, 0>, 0.15 }
            sphere { <0, 1.7, 0>, 0.25 pigment { rgb <0.2, 0.3, 1> } }
            rotate z * 20
        }
        rotate y * 40
    }
    union {
        disc { <1.6, 0.01, 0>, y, 0.8, 0.3 }
        triangle { <1.2, 0, 0.5>, <2.2, 0, 0.5>, <1.7, 1.2, 0.5> }
        pigment { rgb <0.3, 0.9, 0.3> }
    }
    pigment { rgb <1, 0.3, 0.2> }
    finish { phong 0.5 }
    translate <0, 0, 0.3>
}
