/*
 * sort.c - sorting doubles in linear time (iso__sort_doubles, util_int.h).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "util_int.h"

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

typedef struct ranked {
  double v;
  size_t row;
} ranked;

static int cmp_ranked(const void *a, const void *b)
{
  const ranked *x = a, *y = b;
  if (x->v != y->v)
    return x->v < y->v ? -1 : 1;
  return (x->row > y->row) - (x->row < y->row);
}

/* The IEEE bits of v as a key whose unsigned order is v's order: negative
 * values have every bit flipped, the others their sign bit set. */
static uint64_t order_key(double v)
{
  uint64_t b;
  memcpy(&b, &v, sizeof b);
  return b >> 63 ? ~b : b | 0x8000000000000000ULL;
}

static double key_value(uint64_t k)
{
  uint64_t b = k >> 63 ? k & 0x7fffffffffffffffULL : ~k;
  double v;
  memcpy(&v, &b, sizeof v);
  return v;
}

void iso__sort_doubles(double *v, size_t *rows, size_t n)
{
  if (n < 2)
    return;
  uint64_t *k = malloc(2 * n * sizeof *k);
  size_t *r = rows ? malloc(2 * n * sizeof *r) : NULL;
  size_t *count = malloc(65536 * sizeof *count);
  if (!k || (rows && !r) || !count) {
    free(k);
    free(r);
    free(count);
    if (rows) { /* the slow way, same order */
      ranked *t = malloc(n * sizeof *t);
      if (!t)
        return;
      for (size_t i = 0; i < n; i++)
        t[i] = (ranked){v[i], rows[i]};
      qsort(t, n, sizeof *t, cmp_ranked);
      for (size_t i = 0; i < n; i++) {
        v[i] = t[i].v;
        rows[i] = t[i].row;
      }
      free(t);
    } else
      qsort(v, n, sizeof *v, cmp_double);
    return;
  }
  uint64_t *a = k, *b = k + n;
  size_t *ra = r, *rb = r ? r + n : NULL;
  for (size_t i = 0; i < n; i++) {
    a[i] = order_key(v[i]);
    if (r)
      ra[i] = rows[i];
  }
  /* four stable counting passes of 16 bits, lowest first */
  for (int pass = 0; pass < 4; pass++) {
    int sh = 16 * pass;
    memset(count, 0, 65536 * sizeof *count);
    for (size_t i = 0; i < n; i++)
      count[(a[i] >> sh) & 0xffff]++;
    if (count[(a[0] >> sh) & 0xffff] == n)
      continue; /* every key has this digit: nothing moves */
    size_t sum = 0;
    for (size_t d = 0; d < 65536; d++) {
      size_t c = count[d];
      count[d] = sum;
      sum += c;
    }
    for (size_t i = 0; i < n; i++) {
      size_t at = count[(a[i] >> sh) & 0xffff]++;
      b[at] = a[i];
      if (r)
        rb[at] = ra[i];
    }
    uint64_t *t = a;
    a = b;
    b = t;
    size_t *tr = ra;
    ra = rb;
    rb = tr;
  }
  for (size_t i = 0; i < n; i++) {
    v[i] = key_value(a[i]);
    if (r)
      rows[i] = ra[i];
  }
  free(k);
  free(r);
  free(count);
}
