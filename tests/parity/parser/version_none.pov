// version_none.pov - no #version and no assumed_gamma: POV-Ray reads it as a
// pre-3.7 scene (gamma correction off) and warns twice.
camera { location <0, 3, -7> look_at <0, 0.7, 0> angle 50 }
background { color rgb <0.2, 0.3, 0.5> }
light_source { <-4, 8, -6> color rgb <1, 0.95, 0.9> }
light_source { <5, 4, -3> color rgb <0.3, 0.35, 0.45> }
plane { y, 0 pigment { rgb <0.55, 0.5, 0.45> } finish { diffuse 0.7 } }
sphere { <-1.2, 0.8, 0>, 0.8 pigment { rgb <0.8, 0.25, 0.2> } finish { phong 0.6 phong_size 60 } }
sphere { <1.1, 0.6, -0.6>, 0.6 pigment { rgb <0.2, 0.45, 0.8> } finish { specular 0.5 roughness 0.02 } }
box { <0.2, 0, 0.8>, <1.8, 1.2, 2.0> pigment { rgb <0.9, 0.8, 0.3> } finish { ambient 0.15 } }
