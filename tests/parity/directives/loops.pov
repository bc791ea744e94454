// loops.pov - #while and #for build a grid of spheres (directives parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.5, 0> }
light_source { <-5, 10, -6> rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.68, 0.62> } }
#declare Row = 0;
#while (Row < 4)
  #for (Col, -3, 3, 1.5)
    sphere { <Col, 0.35, Row * 1.2>, 0.35
             pigment { rgb <0.2 + Row / 5, 0.5, 0.9 - (Col + 3) / 8> }
             finish { phong 0.6 phong_size 40 } }
  #end
  #declare Row = Row + 1;
#end
// a fractional step: POV-Ray runs it 11 times (0, 0.1, ..., 1.0)
#for (T, 0, 1, 0.1)
  sphere { <T * 6 - 3, 2.2 + T, 3>, 0.12 pigment { rgb <1, T, 0> } }
#end
// a loop that does not run, and a reversed one
#for (K, 5, 1) sphere { 0, 10 } #end
#for (K, 2, 0, -1) box { <K - 4.2, 1.6, -1>, <K - 3.8, 2, -0.6> pigment { rgb <0.3, 0.9, 0.3> } } #end
