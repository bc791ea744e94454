// shapes_edges.pov - every shape at its edge cases (a fuzz seed; the replay
// asserts only that the core ends cleanly): a hole wider than its disc, a
// cone to a point, an open tube seen along its axis, a triangle with two
// equal corners (dropped), a mesh with one, shapes tiny and large.
camera { location <0, 0.5, -6> look_at 0 }
light_source { <0, 0, -10> rgb 1 }
disc { 0, z, 1, 2 }
disc { <0, 0, 1e-4>, <1e-6, 0, 1>, 1e-5, 0 }
cone { <-2, 0, 0>, 1, <-2, 1e-4, 0>, 0 open }
cylinder { <0, 0, -3>, <0, 0, 3>, 0.5 open }
cylinder { <1e-4, 0, 0>, <0, 1e-4, 0>, 1e-4 }
triangle { <1, 1, 1>, <1, 1, 1>, <2, 3, 4> }
smooth_triangle { 0, x, x, y, y, -x pigment { rgb 1 } }
mesh { triangle { 0, x, x } triangle { <9000, 0, 0>, <0, 9000, 0>, <0, 0, 9000> } inside_vector 0 scale -1 }
cone { 0, 0, <0, 1000, 0>, 1000 }
