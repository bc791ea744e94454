// a seed for the parser fuzzer: every transform form, nested blocks,
// declared transforms, inverse, degenerate values
#declare T = transform { rotate <10, 20, 30> scale <1, 2, 3> translate <1, 0, 0> }
#declare U = transform { T inverse }
#declare V = transform U
camera { location <0, 1, -5> look_at 0 }
light_source { <3, 5, -4> rgb 1 }
plane { y, -1 rotate <5, 0, 3> scale <1, 2, 1> transform T }
sphere { 0, 1 scale <1, 0.5, 2> rotate x * 45 transform { V transform { T } inverse } }
box { -1, 1 matrix <1, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> rotate 90 scale -1 }
sphere { <1, 2, 3>, 0.5 rotate <0, 90, 0> scale <-1, 1, 1> translate y }
box { 0, 1 scale <1e-3, 1e3, 1> }
sphere { 0, 1 matrix <0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0> }
