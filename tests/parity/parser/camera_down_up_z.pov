// camera_down_up_z.pov - straight down with up z: still the default sky, so
// still POV-Ray's warning; up z with the default direction z makes the
// handedness (up x direction).right zero, which POV-Ray counts as
// left-handed: the image is mirrored.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 8, 0> up z look_at <0, 0, 0> angle 60 }
background { color rgb <0.2, 0.3, 0.5> }
light_source { <-4, 8, -6> color rgb <1, 0.95, 0.9> }
light_source { <5, 4, -3> color rgb <0.3, 0.35, 0.45> }
plane { y, 0 pigment { rgb <0.55, 0.5, 0.45> } finish { diffuse 0.7 } }
sphere { <-1.2, 0.8, 0>, 0.8 pigment { rgb <0.8, 0.25, 0.2> } finish { phong 0.6 phong_size 60 } }
sphere { <1.1, 0.6, -0.6>, 0.6 pigment { rgb <0.2, 0.45, 0.8> } finish { specular 0.5 roughness 0.02 } }
box { <0.2, 0, 0.8>, <1.8, 1.2, 2.0> pigment { rgb <0.9, 0.8, 0.3> } finish { ambient 0.15 } }
