/* noise.h - POV-Ray 3.7's solid noise, its vector form, and turbulence
 * (fractal sums of them), for the noise patterns (pattern.c).
 *
 * The lattice hash is POV-Ray's: a permutation of 0..4095 shuffled by its
 * seeded generator, built once per scene into the caller's block
 * (sr_noise_hash_build: 8 KB of RAM, only when a scene has a noise pattern);
 * the 267 lattice values are POV-Ray's constant table (noise_table.c,
 * 1 068 bytes of flash). Fixed point evaluates the lattice cell and the
 * fraction exactly from a 64-bit point, then Q16.16, so every
 * architecture gives the same bits. */
#ifndef SR_NOISE_H
#define SR_NOISE_H

#include "scanray/scanray.h"
#include "vec.h"

/* A point in a pattern's space: fixed point keeps it in 64 bits (Q16.16),
 * since a hit point far along a plane times a pattern scale leaves Q16.16. */
#if SR_FIXED
typedef int64_t sr_pq;
#else
typedef float sr_pq;
#endif
typedef struct sr_pq3 {
    sr_pq x, y, z;
} sr_pq3;

#define SR_NOISE_HASH_SIZE 4096          /* POV-Ray's hash table (it keeps a doubled copy) */
#define SR_NOISE_MAX_OCTAVES 10          /* POV-Ray clamps octaves to 1..10 */

/* POV-Ray's turbulence parameters: amount (turbulence <v>), octaves 6,
 * omega 0.5, lambda 2. */
typedef struct sr_turb {
    sr_vec3 amount;
    sr_real omega, lambda;
    uint8_t octaves;
} sr_turb;

/* The hash table by POV-Ray's rule (InitTextureTable). */
void sr_noise_hash_build(uint16_t hash[SR_NOISE_HASH_SIZE]);

/* q s (s a scale, |s| < 2^15), exact in fixed point to the rounding of the last bit */
sr_pq sr_pq_mul(sr_pq q, sr_real s);

/* Noise at p in [0, 1]: generator 1 (POV-Ray's original) or 2 (its
 * range-corrected default). */
sr_real sr_noise(const uint16_t *hash, const sr_pq3 *p, int gen);

/* The vector noise (POV-Ray's DNoise), each component about -1.5..1.5. */
sr_vec3 sr_dnoise(const uint16_t *hash, const sr_pq3 *p);

/* Fractal sums over t->octaves: the scalar (POV-Ray's Turbulence) and the
 * vector (DTurbulence) */
sr_real sr_turbulence(const uint16_t *hash, const sr_pq3 *p, const sr_turb *t, int gen);
sr_vec3 sr_dturbulence(const uint16_t *hash, const sr_pq3 *p, const sr_turb *t);

/* POV-Ray's cycloidal(v): sin(2 pi v) */
sr_real sr_cycloidal(sr_pq v);

#endif
