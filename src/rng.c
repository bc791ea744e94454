/* rng.c - counter-based hash generator. */
#include "rng.h"

/* Chris Wellons' lowbias32 finaliser: good avalanche, two multiplies. */
static uint32_t sr_mix32(uint32_t h)
{
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

uint32_t sr_hash4(uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    uint32_t h = sr_mix32(a + 0x9e3779b9u);
    h = sr_mix32(h ^ (b + 0x85ebca6bu));
    h = sr_mix32(h ^ (c + 0xc2b2ae35u));
    h = sr_mix32(h ^ (d + 0x27d4eb2fu));
    return h;
}
