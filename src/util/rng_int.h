/*
 * rng_int.h - the random streams of sweeps and robust samples: splitmix64
 * streams keyed by (seed, tag, k), uniform and normal draws, and the
 * length-prefixed FNV-1a block hash of fingerprints.  Header-only.
 */
#ifndef ISOLAYOUT_RNG_INT_H
#define ISOLAYOUT_RNG_INT_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#define ISO__FNV_OFFSET 0xcbf29ce484222325ULL
#define ISO__FNV_PRIME 0x100000001b3ULL
#define ISO__GOLDEN 0x9e3779b97f4a7c15ULL

/* FNV-1a 64 of len bytes continuing from h (start with ISO__FNV_OFFSET). */
static inline uint64_t iso__fnv1a_more(uint64_t h, const void *data, size_t len)
{
  const unsigned char *p = data;
  for (size_t i = 0; i < len; i++) {
    h ^= p[i];
    h *= ISO__FNV_PRIME;
  }
  return h;
}

/* A length (8 bytes, little endian) then the bytes: concatenations of
 * different splits hash differently. */
static inline uint64_t iso__fnv1a_block(uint64_t h, const void *data, size_t len)
{
  unsigned char n[8];
  uint64_t l = (uint64_t)len;
  for (int i = 0; i < 8; i++)
    n[i] = (unsigned char)(l >> (8 * i));
  return iso__fnv1a_more(iso__fnv1a_more(h, n, 8), data, len);
}

/* splitmix64's output function (a bijection of 64-bit words). */
static inline uint64_t iso__mix64(uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

typedef struct iso_rng {
  uint64_t s;
} iso_rng;

/* The stream of (seed, tag, k): state mix64(mix64(seed ^ tag) ^ k * GOLDEN),
 * then splitmix64 steps.  Sweep cases use tag 0 and k = the case index. */
static inline iso_rng iso__rng_stream(uint64_t seed, uint64_t tag, uint64_t k)
{
  iso_rng r = {iso__mix64(iso__mix64(seed ^ tag) ^ (k * ISO__GOLDEN))};
  return r;
}

static inline uint64_t iso__rng_next(iso_rng *r)
{
  r->s += ISO__GOLDEN;
  return iso__mix64(r->s);
}

/* [0, 1): the top 53 bits. */
static inline double iso__rng_uniform(iso_rng *r)
{
  return (double)(iso__rng_next(r) >> 11) * 0x1p-53;
}

/* Standard normal by Box-Muller from two uniforms: u1 in (0, 1], u2 in
 * [0, 1); z = sqrt(-2 ln u1) cos(2 pi u2) (the sine half is not used, so
 * every normal costs exactly two draws). */
static inline double iso__rng_normal(iso_rng *r)
{
  double u1 = (double)((iso__rng_next(r) >> 11) + 1) * 0x1p-53;
  double u2 = iso__rng_uniform(r);
  return sqrt(-2.0 * log(u1)) * cos(6.283185307179586476925286766559 * u2);
}

#endif
