// rotate.pov - rotate <x,y,z> on a box (x, then y, then z, degrees), a
// sphere (its centre turns) and a plane (xform parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 rotate <0, 0, 4> pigment { rgb <0.7, 0.68, 0.62> } }
box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> rotate <30, 45, 20> translate <-1.6, 1.2, 0>
      pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.5 } }
box { <0, 0, 0>, <1.5, 0.3, 0.6> rotate y * -35 rotate x * 10 translate <0.6, 0.2, -0.5>
      pigment { rgb <0.2, 0.5, 0.9> } }
sphere { <1.5, 0.6, 0>, 0.6 rotate <0, 60, 0> translate <0.5, 0, 0.8> pigment { rgb <0.3, 0.8, 0.3> } }
