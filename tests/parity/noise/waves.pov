// waves.pov - the wave types on onion and spotted (noise parity).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> rgb 1 }
box { <-6, -1, -3>, <0, 0, 6> pigment { onion sine_wave scale 0.8 } }
box { <0, -1, -3>, <6, 0, 6> pigment { onion scallop_wave frequency 2 scale 0.8 } }
sphere { <-1.3, 1.2, 0.5>, 1.1 pigment { spotted cubic_wave frequency 3 scale 0.5 } }
sphere { <1.3, 1.2, 0.5>, 1.1 pigment { marble ramp_wave turbulence 0.3 scale 0.6 } }
