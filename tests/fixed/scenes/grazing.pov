// grazing.pov - one convex object (OBJECT, replaced by the test) on no floor,
// lit by a light almost in its tangent plane: no shadow acne allowed, so the
// image must equal the same scene with the light shadowless.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> }
light_source { <-100, LIGHT_Y, 3> color rgb 1 SHADOWLESS }
OBJECT
