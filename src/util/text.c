/*
 * text.c - growing text buffers, CSV and JSON text, and the exact %.17g
 * number writer (text_int.h).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "text_int.h"

int iso__sb_grow(iso_sbuf *b, size_t need)
{
  if (b->oom)
    return -1;
  size_t cap = b->cap ? b->cap : 1024;
  while (cap < need)
    cap *= 2;
  char *q = realloc(b->p, cap);
  if (!q) {
    b->oom = 1;
    return -1;
  }
  b->p = q;
  b->cap = cap;
  return 0;
}

void iso__sb_free(iso_sbuf *b)
{
  free(b->p);
  *b = (iso_sbuf){0};
}

/* Decimal digits of v into out (no terminator); returns the length. */
size_t iso__fmt_size(char *out, size_t v)
{
  char tmp[24];
  size_t n = 0;
  do {
    tmp[n++] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  for (size_t k = 0; k < n; k++)
    out[k] = tmp[n - 1 - k];
  return n;
}

/* The 17 significant digits of |v| = m 2^e (m < 2^53, e <= 0) correctly
 * rounded, exactly: D = round(m 10^k / 2^-e) in 128-bit integers, with k
 * chosen so that 10^16 <= D < 10^17, i.e. |v| ~ D 10^-k.  Ties go to even
 * (what printf does in the default rounding mode).  Covers 1e-6 <= |v| <
 * 2^53 (k <= 22 keeps m 10^k below 2^127); returns 0 outside, where the
 * caller uses snprintf.  OUT: digits[17], *x10 the decimal exponent X of
 * the first digit (|v| = d.ddd 10^X). */
static int digits17(double a, char digits[17], int *x10)
{
  static const uint64_t p10[23] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL,
                                   1000000ULL, 10000000ULL, 100000000ULL, 1000000000ULL,
                                   10000000000ULL, 100000000000ULL, 1000000000000ULL,
                                   10000000000000ULL, 100000000000000ULL,
                                   1000000000000000ULL, 10000000000000000ULL,
                                   100000000000000000ULL, 1000000000000000000ULL,
                                   10000000000000000000ULL, 0, 0, 0};
  if (!(a >= 1e-6 && a < 9007199254740992.0))
    return 0;
  int ex;
  double fr = frexp(a, &ex);
  uint64_t m = (uint64_t)ldexp(fr, 53);
  int shift = 53 - ex; /* a = m / 2^shift */
  if (shift <= 0 || shift >= 127)
    return 0;
  int X = (int)floor(log10(a));
  const unsigned __int128 lo17 = (unsigned __int128)p10[16], hi17 = lo17 * 10;
  for (int tries = 0; tries < 3; tries++) {
    int k = 16 - X;
    if (k < 0 || k > 22)
      return 0;
    unsigned __int128 pk = k <= 19 ? (unsigned __int128)p10[k]
                                   : (unsigned __int128)p10[19] * p10[k - 19];
    unsigned __int128 N = (unsigned __int128)m * pk;
    unsigned __int128 D = N >> shift, R = N - (D << shift), half = (unsigned __int128)1
                                                                     << (shift - 1);
    if (D < lo17) {
      X--;
      continue;
    }
    if (D >= hi17) {
      X++;
      continue;
    }
    if (R > half || (R == half && (D & 1)))
      D++;
    if (D == hi17) {
      D = lo17;
      X++;
    }
    uint64_t d = (uint64_t)D;
    for (int i = 16; i >= 0; i--) {
      digits[i] = (char)('0' + d % 10);
      d /= 10;
    }
    *x10 = X;
    return 1;
  }
  return 0;
}

/* v as %.17g into out[32]; 0 (nothing) when v is not finite.  Byte for
 * byte what printf("%.17g") writes (the test suite compares the two on
 * many values), without its cost: exact integers below 2^53 print their
 * digits, most other values go through digits17(), the rest (tiny and huge
 * magnitudes) through snprintf. */
size_t iso__format_double(char *out, double v)
{
  if (!isfinite(v))
    return 0;
  double a = fabs(v);
  size_t n = 0;
  if (a < 9007199254740992.0 && a == floor(a) && (v != 0 || !signbit(v))) {
    if (v < 0)
      out[n++] = '-';
    return n + iso__fmt_size(out + n, (size_t)a);
  }
  char dg[17];
  int X;
  if (!digits17(a, dg, &X)) {
    int w = snprintf(out, 32, "%.17g", v);
    return w > 0 && w < 32 ? (size_t)w : 0;
  }
  int last = 16; /* the last digit kept: trailing zeros go */
  while (last > 0 && dg[last] == '0')
    last--;
  if (v < 0)
    out[n++] = '-';
  if (X >= -4 && X < 17) {
    /* %f style with 16 - X decimals */
    if (X < 0) {
      out[n++] = '0';
      out[n++] = '.';
      for (int z = 0; z < -X - 1; z++)
        out[n++] = '0';
      for (int i = 0; i <= last; i++)
        out[n++] = dg[i];
    } else {
      for (int i = 0; i <= X; i++)
        out[n++] = dg[i];
      if (last > X) {
        out[n++] = '.';
        for (int i = X + 1; i <= last; i++)
          out[n++] = dg[i];
      }
    }
    return n;
  }
  /* %e style: d.ddde-XX (two exponent digits at least) */
  out[n++] = dg[0];
  if (last > 0) {
    out[n++] = '.';
    for (int i = 1; i <= last; i++)
      out[n++] = dg[i];
  }
  out[n++] = 'e';
  out[n++] = X < 0 ? '-' : '+';
  int ax = X < 0 ? -X : X;
  if (ax >= 100)
    out[n++] = (char)('0' + ax / 100);
  out[n++] = (char)('0' + ax / 10 % 10);
  out[n++] = (char)('0' + ax % 10);
  return n;
}

/* Text for a journal line: tabs, newlines and other control bytes become
 * spaces, so a field never breaks the line's structure. */
void iso__clean_text(char *s)
{
  for (unsigned char *p = (unsigned char *)s; *p; p++)
    if (*p < 0x20 || *p == 0x7f)
      *p = ' ';
}

/* A CSV cell: quoted (RFC 4180) when it holds a comma, quote or space at
 * either end. */
void iso__sb_csv_text(iso_sbuf *b, const char *s)
{
  size_t n = strlen(s);
  int quote = strpbrk(s, ",\"") != NULL || (n && (s[0] == ' ' || s[n - 1] == ' '));
  if (!quote) {
    iso__sb_put(b, s, n);
    return;
  }
  iso__sb_putc(b, '"');
  for (const char *p = s; *p; p++) {
    if (*p == '"')
      iso__sb_putc(b, '"');
    iso__sb_putc(b, *p);
  }
  iso__sb_putc(b, '"');
}

/* A JSON string literal (control bytes were cleaned already). */
void iso__sb_json_text(iso_sbuf *b, const char *s)
{
  iso__sb_putc(b, '"');
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p == '"' || *p == '\\')
      iso__sb_putc(b, '\\');
    if (*p < 0x20)
      iso__sb_putc(b, ' ');
    else
      iso__sb_putc(b, (char)*p);
  }
  iso__sb_putc(b, '"');
}

void iso__hex16(char out[16], uint64_t h)
{
  static const char digits[] = "0123456789abcdef";
  for (int k = 15; k >= 0; k--) {
    out[k] = digits[h & 15];
    h >>= 4;
  }
}
