// clock.pov - clock (0 by default), clock_on (false), clock_delta and the
// other single-frame values as POV-Ray 3.7 gives them (optics parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb <0.8, 0.8, 0.7> } }
#if (clock_on)
  sphere { <0, 0.5, 0>, 1 pigment { rgb <1, 0, 0> } }
#else
  sphere { <clock * 3 - 1.2, 0.5 + clock_delta, initial_clock + final_clock>, 1 + frame_number
           pigment { rgb <0.2, 0.6 + initial_frame + final_frame, 0.9> } }
#end
box { <0.8, -0.95, -0.5>, <1.8, 0 + clock * 4, 0.5> rotate y * (30 + 90 * clock) pigment { rgb <0.9, 0.6, 0.2> } }
