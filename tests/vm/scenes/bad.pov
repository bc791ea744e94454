// bad.pov - check-vm's failing scene: the sphere's radius and brace are
// missing, so scanray must refuse it (exit non-zero, error LED on).
#version 3.7;
camera { location <0, 1, -4> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb <1, 1, 1> }
sphere { <0, 0, 0>
