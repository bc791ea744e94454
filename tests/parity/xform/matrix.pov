// matrix.pov - matrix <a..l> (a shear and a turn with a move), and
// matrix after rotate (xform parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.68, 0.62> } }
box { <-0.6, 0, -0.6>, <0.6, 1.4, 0.6>
      matrix < 1, 0, 0,
               0.5, 1, 0,
               0, 0, 1,
               -1.8, 0, 0 >
      pigment { rgb <0.9, 0.4, 0.2> } }
sphere { 0, 0.7
      matrix < 0.8660254, 0, 0.5,  0, 1.2, 0,  -0.5, 0, 0.8660254,  0.4, 0.84, 0.3 >
      pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.6 } }
box { -0.5, 0.5 rotate z * 20
      matrix < 1, 0, 0.4,  0, 1, 0,  0, 0, 1,  2, 0.6, -0.4 >
      pigment { rgb <0.4, 0.9, 0.4> } }
