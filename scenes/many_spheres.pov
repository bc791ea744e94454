// many_spheres.pov - 528 spheres (24 x 22) on a plane: a load test for the
// intersection loop (no bounding hierarchy in the scene language, so every
// ray meets every object unless the renderer builds its own acceleration).
// The field is a #while loop over a jittered grid. Its random numbers are a
// Lehmer generator mod the prime 16381 (multiplier 123) stepped by Schrage's
// method, so every intermediate is an integer of magnitude <= 16381 and every
// coordinate a multiple of 1/1024: float, Q16.16 and POV-Ray's doubles all
// compute the same numbers exactly. tests/tools/gen_many_spheres.sh writes the
// same scene with the loop expanded (tests/cli checks both render alike).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

#declare Shiny = finish { ambient 0.1 diffuse 0.7 phong 0.7 phong_size 50 }
#declare Matte = finish { ambient 0.1 diffuse 0.8 }
#declare Floor = texture { pigment { color rgb <0.35, 0.33, 0.3> } finish { ambient 0.1 diffuse 0.7 } }

camera {
  location <0, 6, -9>
  look_at  <0, 0, 1.5>
  right 1.33 * x
  up y
  direction 1.2 * z
}
background { color rgb <0.1, 0.12, 0.18> }

light_source { <-6, 12, -6> color rgb <1, 1, 1> }
light_source { <8, 5, -2>   color rgb <0.3, 0.3, 0.35> }

plane { y, 0 texture { Floor } }

// ---- the field (gen_many_spheres.sh expands from here to the end)
// Keep N of the 528 spheres, evenly spread: sphere i is drawn when
// (i * Keep) mod 528 < Keep (the bench's BVH section sets it).
#declare Keep = 528;
#declare S = 2024;                  // the generator's state, 1 .. 16380
// S = 123 S mod 16381 without a product above 16381: 16381 = 123 * 133 + 22
#macro Step()
  #declare S = 123 * mod(S, 133) - 22 * div(S, 133);
  #if (S < 0) #declare S = S + 16381; #end
#end
#declare Spread = 0;                // (i * Keep) mod 528, kept below 528
#declare J = 0;
#while (J < 22)
  #declare I = 0;
  #while (I < 24)
    // the grid 0.5 apart, each position jittered by up to +-0.1
    Step() #declare X = I * 0.5 - 5.75 + (mod(S, 205) - 102) / 1024;
    Step() #declare Z = J * 0.5 - 2 + (mod(S, 205) - 102) / 1024;
    Step() #declare R = (113 + mod(S, 112)) / 1024;           // 0.110 .. 0.219
    Step() #declare CR = (154 + mod(S, 820)) / 1024;          // 0.150 .. 0.951
    Step() #declare CG = (154 + mod(S, 820)) / 1024;
    Step() #declare CB = (154 + mod(S, 820)) / 1024;
    Step()
    #if (Spread < Keep)
      sphere { <X, R, Z>, R pigment { color rgb <CR, CG, CB> }
               #if (mod(S, 3) = 0) finish { Matte } #else finish { Shiny } #end }
    #end
    #declare Spread = mod(Spread + Keep, 528);
    #declare I = I + 1;
  #end
  #declare J = J + 1;
#end
