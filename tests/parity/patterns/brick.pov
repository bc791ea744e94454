// brick.pov - brick with its defaults, and with colours, brick_size and
// mortar (patterns parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1.5, 0> }
light_source { <-4, 8, -9> rgb 1 }
box { <-6, -1, -3>, <6, 0, 4> pigment { brick scale 0.1 } }
box { <-4, 0, 0>, <4, 4, 1>
      pigment { brick rgb <0.8, 0.8, 0.75>, rgb <0.55, 0.2, 0.1> brick_size <0.8, 0.3, 0.5> mortar 0.04 } }
