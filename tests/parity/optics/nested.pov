// nested.pov - transparency inside transparency: three concentric spheres
// (filter, transmit, filter) over a floor: 6 surfaces, past max_trace_level 5,
// as POV-Ray's continued rays take no trace level (optics parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> }
light_source { <2, 8, -5> color rgb 1 }
plane { y, -1 pigment { checker rgb <1, 0.9, 0.7> rgb <0.1, 0.2, 0.5> } }
sphere { <0, 0.5, 0>, 1.5 pigment { rgbf <0.7, 0.9, 1, 0.8> } finish { phong 0.8 } }
sphere { <0, 0.5, 0>, 1.0 pigment { rgbt <1, 0.5, 0.2, 0.6> } }
sphere { <0, 0.5, 0>, 0.5 pigment { rgbf <1, 1, 0.2, 0.5> } finish { reflection 0.3 } }
