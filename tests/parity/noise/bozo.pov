// bozo.pov - bozo with its default map, and with a color_map, scaled (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <6, 0, 6> pigment { bozo scale 0.7 } }
sphere { <0, 1.2, 0.5>, 1.2 pigment { bozo color_map { [0 rgb <1, 0.2, 0.1>] [0.5 rgb <0.1, 0.3, 1>] [1 rgb 1] } scale 0.4 } }
