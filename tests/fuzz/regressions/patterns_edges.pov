// patterns_edges.pov - a fuzz seed of pattern edge cases (not a crash found):
// every pattern, maps at their limits, transforms near the range, a
// declared pattern modified, #default with a pattern, a sky_sphere.
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> rgb 1 }
#default { pigment { hexagon rgb 1, rgb 0.5, rgb 0 } finish { ambient 0.2 } }
#declare P = pigment { gradient <1e-5, 0, 3> color_map { [-100 rgb 1] [-100 rgb 0] [1e4 rgb 0.5] } frequency -3 phase 1e4 }
plane { y, -1 pigment { P scale <0.01, 1e4, -1> rotate <1e3, -720, 0.001> translate <16, 0, -16> } }
sphere { 0, 1 pigment { brick brick_size 1e-4 mortar 1e4 } scale 1e-3 translate 1e3 }
box { -1, 1 pigment { checker } }
sky_sphere { pigment { gradient -y color_map { [0 rgb 0] [1 rgb 1] } } rotate <0, 0, 1e4> scale -1 }
