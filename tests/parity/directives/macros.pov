// macros.pov - #macro with parameters, #local, loops in a body, a macro as an expression (directives parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> }
light_source { <4, 9, -6> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
#macro Ball(P, R, C)
  sphere { P + <0, R, 0>, R pigment { rgb C } finish { phong 0.5 } }
#end
#macro Sq(X) (X * X) #end
#macro Row(N, Z)
  #local I = 0;
  #while (I < N)
    Ball(<I - N / 2, 0, Z>, 0.3 + I / 20, <I / N, 0.5, 1 - I / N>)
    #local I = I + 1;
  #end
#end
Row(5, 0)
Row(3, 2)
#declare Big = Sq(0.9);
Ball(<3, 0, -1>, Big, <1, 1, 0>)
