// transform.pov - transform { } blocks, #declare'd transforms used by name
// and inside a block, and inverse (xform parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5> rgb 1 }
plane { y, 0 pigment { rgb <0.7, 0.68, 0.62> } }
#declare Tilt = transform { rotate <20, 30, 0> scale <1, 1.5, 1> }
#declare Lift = transform { translate <0, 1, 0> }
#declare Both = transform { Tilt Lift }
box { -0.5, 0.5 transform Tilt translate <-2, 0.9, 0> pigment { rgb <0.9, 0.4, 0.2> } }
box { -0.5, 0.5 transform { Both translate <-0.3, 0, 0> } pigment { rgb <0.2, 0.5, 0.9> } }
// inverse: the block undone (a rotation back, then a move back down)
box { -0.5, 0.5 transform Both transform { Both inverse } translate <1.4, 0.5, 0> pigment { rgb <0.3, 0.8, 0.3> } }
sphere { 0, 0.5 transform { translate <2.6, 0, 0> scale <1, 2, 1> inverse } scale <1, 2, 1> translate <0, 0.6, 0> pigment { rgb <0.8, 0.8, 0.2> } }
