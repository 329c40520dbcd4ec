/**
 * @file rng.h
 * @brief Seeded pseudo-random numbers, reproducible bit for bit on every platform.
 *
 * xoshiro256** (Blackman & Vigna 2018) seeded through splitmix64, and standard
 * normal deviates by Marsaglia's polar method. All state is in the struct, so
 * randomness is injected: two generators with the same seed give the same
 * sequence, whatever else the program does.
 */
#ifndef AUV_RNG_H
#define AUV_RNG_H

#include <stdint.h>

typedef struct {
    uint64_t s[4]; /**< xoshiro256** state (never all zero) */
    double spare;  /**< second deviate of the last polar pair [-] */
    int has_spare; /**< 1 when spare holds an unused deviate */
} rng_t;

/** Seeds the generator; any seed, including 0, is valid. */
void rng_seed(rng_t *self, uint64_t seed);
/** Next raw 64-bit output. */
uint64_t rng_next(rng_t *self);
/** Uniform deviate in [0, 1) with 53 random bits. */
double rng_uniform(rng_t *self);
/** Standard normal deviate (mean 0, variance 1). */
double rng_normal(rng_t *self);

#endif
