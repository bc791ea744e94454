// a seed for the parser fuzzer: union, merge, object { }, declared objects
// (single, unions, meshes, quadrics), group modifiers, nesting, misuse
#declare B = sphere { 0, 1 pigment { rgb 0.5 } finish { phong 1 } }
#declare U = union { object { B } box { -1, 1 rotate 45 * y } cylinder { 0, y, 0.5 } pigment { checker } }
#declare M = mesh { triangle { 0, x, y } smooth_triangle { 0, y, x, z, y, x } }
#declare Q = quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
camera { location <0, 1, -5> look_at 0 }
light_source { <3, 5, -4> rgb 1 }
union { object { U scale <1, 2, 1> } object { M } merge { object { B } sphere { x, 1 } } rotate 30 no_shadow hollow inverse }
object { U pigment { rgb 1 } translate x matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }
object { object { object { B } } texture { pigment { rgb 1 } } }
union { union { union { union { sphere { 0, 1 } } } } scale 0 }
object { Q }
object { U } object { }
union { sphere { 0, 1 } pigment { rgb 1 } sphere { 0, 1 } }
#declare U = union { object { U } object { U translate x } }
