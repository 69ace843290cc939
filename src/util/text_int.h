/*
 * text_int.h - growing text buffers and exact number text (text.c): what
 * the sweep rows, the journal and the summaries are written with.
 */
#ifndef ISOLAYOUT_TEXT_INT_H
#define ISOLAYOUT_TEXT_INT_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* A growing NUL-terminated text.  A failed growth sets oom and drops every
 * later write: check oom once at the end. */
typedef struct iso_sbuf {
  char *p;
  size_t len, cap;
  int oom; /* a growth failed: the text is incomplete */
} iso_sbuf;

/* Room for need bytes (including the NUL): 0, or -1 and oom set. */
int iso__sb_grow(iso_sbuf *b, size_t need);
void iso__sb_free(iso_sbuf *b);

static inline void iso__sb_put(iso_sbuf *b, const char *s, size_t n)
{
  if (b->len + n + 1 > b->cap && iso__sb_grow(b, b->len + n + 1))
    return;
  memcpy(b->p + b->len, s, n);
  b->len += n;
  b->p[b->len] = '\0';
}

static inline void iso__sb_puts(iso_sbuf *b, const char *s) { iso__sb_put(b, s, strlen(s)); }
static inline void iso__sb_putc(iso_sbuf *b, char c) { iso__sb_put(b, &c, 1); }

/* A CSV cell: quoted (RFC 4180) when it holds a comma, quote or space at
 * either end. */
void iso__sb_csv_text(iso_sbuf *b, const char *s);
/* A JSON string literal (control bytes cleaned already, see below). */
void iso__sb_json_text(iso_sbuf *b, const char *s);
/* Tabs, newlines and other control bytes of s become spaces, so a field
 * never breaks a line's structure. */
void iso__clean_text(char *s);

/* Decimal digits of v into out (no terminator); returns the length. */
size_t iso__fmt_size(char *out, size_t v);
/* v as printf("%.17g") writes it, into out[32] (no terminator); returns
 * the length, 0 for a non-finite v (an empty CSV cell, a JSON null).  The
 * rows' number format: exact, and several times faster than printf. */
size_t iso__format_double(char *out, double v);
/* h as 16 lowercase hex digits (no terminator). */
void iso__hex16(char out[16], uint64_t h);

#endif
