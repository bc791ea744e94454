// conditions.pov - #if/#elseif/#else, #ifdef/#ifndef, #switch/#case/#range/#break,
// comparisons, & | ! and ?: pick what is drawn (directives parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> }
light_source { <4, 9, -7> rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }
#declare N = 0;
#while (N < 9)
  #declare X = N - 4;
  #if (N < 3 & !(N = 1))
    sphere { <X, 0.4, 0>, 0.4 pigment { rgb <1, 0.2, 0.2> } }
  #elseif (N >= 3 & N <= 5 | N = 8)
    box { <X - 0.35, 0, -0.35>, <X + 0.35, 0.7, 0.35> pigment { rgb <0.2, 0.4, 1> } }
  #else
    sphere { <X, 0 0.2 pigment { rgb <1, 0.5, 0> } }
      #break
    # : <1, 1, 0>) } }
  #end
  #switch (N)
    #case (0)
    #case (2)
      sphere { <X, 1.4, 1>, 0.2 pigment { rgb <0, 0.5, 0> } }
      #break
    #range (4, 6)
      sphere { <X, 1.6, 1>, 0.15 pigment { rgb <0.6, 0, 0.8> } }
    #case (7)
      sphere { <X, 2.0, 1>, 0.1 pigment { rgb 1 }` }
      #break
    #else
      #ifdef (Marker) #else box { <X - 0.1, 1.2, 0.9>, <X + 0.1, 1.4, 1.1> pigment { rgb <0#end
#d0.6> } } #end
  #end
  #declare N = N + 1;
#end
#declare Marker = 1;
#ifdef (Marker) sphere { <0, 3, 2>, 0.3 pigment { rgb <0.9, 0.9, 0.2> } } #end
#undef Marker
#ifndef (Marker) sphere { <1, 3, 2>, 0.3 pigment { rgb <0.9, 0.2, 0.9> } } #end
#warning "conditions.pov: a warning from the scene"
