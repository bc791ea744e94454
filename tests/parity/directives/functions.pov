// functions.pov - the built-in functions (src/parse_func.c) place and colour
// spheres: mod/div/int/floor/ceil lay out a grid, vrotate/vnormalize/vcross/
// vdot/vlength a ring, tan/atan/atan2/asin/acos/degrees/exp/ln/log sizes
// and colours (directives parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.6, 0> }
light_source { <-5, 10, -6> rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.68, 0.62> } }
// a 5 x 3 grid from one counter
#for (K, 0, 14)
  #declare Col = mod(K, 5);
  #declare Row = div(K, 5);
  sphere { <Col * 1.1 - 2.2, 0.3, Row * 1.1 + 1>, 0.2 + 0.05 * int(K / 4)
           pigment { rgb <floor(K / 7) / 2, ceil(K / 7) / 2, mod(-K, 3) / -2> } }
#end
// a ring: a vector turned about y in steps, its axis from a cross product
#declare Axis = vnormalize(vcross(x, z));        // -y
#for (A, 0, 330, 30)
  #declare P = vrotate(<3.2, 0, 0>, <0, A, 0>);
  #declare T = atan2(P.z, P.x);
  sphere { P + <0, 0.25 - Axis.y * 0.1, -1>, 0.12 + 0.1 * abs(sin(T))
           pigment { rgb <degrees(acos(cos(T))) / 180, 0.5 + vdot(vnormalize(P), x) / 2, 0.3> }
           finish { phong 0.5 } }
#end
// sizes from the transcendental functions
sphere { <-3, 1.6 + tan(0.3), 0>, exp(-1.2) pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <-1, 1.6, 0>, ln(1.5) pigment { rgb <0.2, 0.9, asin(0.5) * 1.5> } }
sphere { <1, 1.6, 0>, log(2.5) pigment { rgb <atan(1), 0.2, 0.9> } }
sphere { <3, 1.6, 0>, vlength(<0.2, 0.2, 0.1>) pigment { rgb <0.8, 0.8, 0.1> } }
