// xform_flat.pov - a sphere squashed 5000 times flatter one way than the
// others: fixed point cannot keep its rays' direction and refuses it at
// load, naming the sphere's line; float renders it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at 0 }
light_source { <-3, 5, -4> rgb 1 }
sphere { 0, 1 scale <1, 0.0002, 1> rotate x * 30 pigment { rgb 1 } }
