// check's error case for port/lm3s6965evb: this does not parse (a sphere
// without its radius), so the board must report it and light "error".
camera { location <0, 1, -3> look_at <0, 0, 0> }
sphere { <0, 0, 0> pigment { color rgb 1 } }
