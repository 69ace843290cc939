/*
 * problem_read.c - typed reads from the YAML tree with positioned
 * diagnostics (see problem_int.h).
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "problem_int.h"
#include "util_int.h"

static const char *kind_name(const ynode *n)
{
  switch (n->kind) {
  case YN_MAP:
    return "a mapping";
  case YN_SEQ:
    return "a sequence";
  case YN_SCALAR:
    break;
  }
  return "a scalar";
}

int iso__pfail(iso_pctx *c, const ynode *n, const char *fmt, ...)
{
  va_list ap;
  c->diag->line = n ? n->line : 1;
  c->diag->column = n ? n->col : 1;
  va_start(ap, fmt);
  vsnprintf(c->diag->message, sizeof c->diag->message, fmt, ap);
  va_end(ap);
  return -1;
}

int iso__poom(iso_pctx *c, const ynode *n, const char *fmt, ...)
{
  va_list ap;
  c->oom = 1;
  c->diag->line = n ? n->line : 1;
  c->diag->column = n ? n->col : 1;
  va_start(ap, fmt);
  vsnprintf(c->diag->message, sizeof c->diag->message, fmt, ap);
  va_end(ap);
  return -1;
}

const ynode *iso__pget(const ynode *map, const char *key)
{
  if (!map || map->kind != YN_MAP)
    return NULL;
  for (size_t i = 0; i < map->n; i++) {
    const ynode *k = map->item[2 * i];
    if (k->kind == YN_SCALAR && strcmp(k->text, key) == 0)
      return map->item[2 * i + 1];
  }
  return NULL;
}

int iso__pexpect_map(iso_pctx *c, const ynode *n, const char *what)
{
  if (n->kind != YN_MAP)
    return iso__pfail(c, n, "%s must be a mapping, got %s", what, kind_name(n));
  return 0;
}

int iso__pexpect_seq(iso_pctx *c, const ynode *n, const char *what)
{
  if (n->kind != YN_SEQ)
    return iso__pfail(c, n, "%s must be a sequence, got %s", what, kind_name(n));
  return 0;
}

/* Levenshtein distance, capped: keys are short. */
size_t iso__edit_distance(const char *a, const char *b)
{
  size_t la = strlen(a), lb = strlen(b);
  if (la > 63 || lb > 63)
    return 64;
  size_t row[64];
  for (size_t j = 0; j <= lb; j++)
    row[j] = j;
  for (size_t i = 1; i <= la; i++) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      size_t up = row[j];
      size_t best = diag + (a[i - 1] != b[j - 1]);
      if (up + 1 < best)
        best = up + 1;
      if (row[j - 1] + 1 < best)
        best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[lb];
}

int iso__pnear(const char *word, size_t distance)
{
  return distance <= 2 || distance * 3 <= strlen(word);
}

int iso__pcheck_keys(iso_pctx *c, const ynode *map, const char *what,
                     const char *const *allowed)
{
  for (size_t i = 0; i < map->n; i++) {
    const ynode *k = map->item[2 * i];
    if (k->kind != YN_SCALAR)
      return iso__pfail(c, k, "keys of %s must be plain names", what);
    for (size_t j = 0; j < i; j++)
      if (strcmp(map->item[2 * j]->text, k->text) == 0)
        return iso__pfail(c, k, "duplicate key '%s' in %s (first at line %d)", k->text,
                          what, map->item[2 * j]->line);
    int ok = 0;
    for (const char *const *a = allowed; *a; a++)
      if (strcmp(*a, k->text) == 0)
        ok = 1;
    if (ok)
      continue;
    const char *best = NULL;
    size_t bd = 0;
    for (const char *const *a = allowed; *a; a++) {
      size_t d = iso__edit_distance(k->text, *a);
      if (!best || d < bd) {
        best = *a;
        bd = d;
      }
    }
    if (best && iso__pnear(k->text, bd))
      return iso__pfail(c, k, "unknown key '%s' in %s; did you mean '%s'?", k->text, what,
                        best);
    return iso__pfail(c, k, "unknown key '%s' in %s", k->text, what);
  }
  return 0;
}

const ynode *iso__prequire(iso_pctx *c, const ynode *map, const char *what, const char *key)
{
  const ynode *v = iso__pget(map, key);
  if (!v)
    iso__pfail(c, map, "%s is missing the required key '%s'", what, key);
  return v;
}

static int is_null(const ynode *n)
{
  return !n->quoted && (n->len == 0 || strcmp(n->text, "~") == 0 ||
                        strcmp(n->text, "null") == 0 || strcmp(n->text, "Null") == 0 ||
                        strcmp(n->text, "NULL") == 0);
}

int iso__pnumber(iso_pctx *c, const ynode *n, const char *what, double *out)
{
  if (n->kind != YN_SCALAR)
    return iso__pfail(c, n, "%s must be a number, got %s", what, kind_name(n));
  if (n->quoted)
    return iso__pfail(c, n, "%s must be a number, got the string \"%.40s\"", what, n->text);
  if (is_null(n))
    return iso__pfail(c, n, "%s must be a number, got null", what);
  const char *s = n->text;
  /* YAML 1.2's .inf and .nan, and strtod's own spellings. */
  const char *t = s + (*s == '+' || *s == '-');
  if (*t == '.' && (t[1] == 'i' || t[1] == 'I' || t[1] == 'n' || t[1] == 'N'))
    t++;
  if (strncasecmp(t, "inf", 3) == 0 || strncasecmp(t, "nan", 3) == 0)
    return iso__pfail(c, n, "%s must be finite, got %s (NaN and infinity are not allowed)",
                      what, s);
  if (strlen(s) != n->len)
    return iso__pfail(c, n, "%s must be a number, got text with a NUL byte", what);
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end != '\0')
    return iso__pfail(c, n, "%s must be a number, got '%.40s'", what, s);
  if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1))
    return iso__pfail(c, n, "%s is out of range: %.40s", what, s);
  *out = v;
  return 0;
}

int iso__pvector(iso_pctx *c, const ynode *n, const char *what, size_t len, double *out)
{
  if (n->kind != YN_SEQ)
    return iso__pfail(c, n, "%s must be a list of %zu numbers, got %s", what, len,
                      kind_name(n));
  if (n->n != len)
    return iso__pfail(c, n, "%s must have %zu numbers, got %zu", what, len, n->n);
  for (size_t i = 0; i < len; i++)
    if (iso__pnumber(c, n->item[i], what, &out[i]))
      return -1;
  return 0;
}

int iso__pstring(iso_pctx *c, const ynode *n, const char *what, const char **out)
{
  if (n->kind != YN_SCALAR)
    return iso__pfail(c, n, "%s must be a string, got %s", what, kind_name(n));
  if (strlen(n->text) != n->len)
    return iso__pfail(c, n, "%s must not contain a NUL byte", what);
  if (!n->quoted && is_null(n))
    return iso__pfail(c, n, "%s must be a string, got null", what);
  *out = n->text;
  return 0;
}

int iso__pbool(iso_pctx *c, const ynode *n, const char *what, int *out)
{
  if (n->kind == YN_SCALAR && !n->quoted) {
    if (!strcmp(n->text, "true") || !strcmp(n->text, "True") || !strcmp(n->text, "TRUE")) {
      *out = 1;
      return 0;
    }
    if (!strcmp(n->text, "false") || !strcmp(n->text, "False") ||
        !strcmp(n->text, "FALSE")) {
      *out = 0;
      return 0;
    }
  }
  if (n->kind == YN_SCALAR)
    return iso__pfail(c, n, "%s must be true or false, got '%.40s'", what, n->text);
  return iso__pfail(c, n, "%s must be true or false", what);
}

/* ---- reading files ------------------------------------------------------- */

static iso_status read_fail(iso_diag *diag, iso_status st, const char *msg, const char *detail)
{
  diag->line = 1;
  diag->column = 1;
  snprintf(diag->message, sizeof diag->message, "%s%s%s", msg, detail ? ": " : "",
           detail ? detail : "");
  return st;
}

iso_status iso__read_file(const char *path, const char *what, char **text, size_t *len,
                          iso_diag *diag)
{
  *text = NULL;
  *len = 0;
  /* O_NONBLOCK: a FIFO or device must not hang the open; only regular files
   * are read. */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    return read_fail(diag, ISO_EIO, "cannot open the file", strerror(errno));
  struct stat st;
  if (fstat(fd, &st) != 0) {
    int e = errno;
    close(fd);
    return read_fail(diag, ISO_EIO, "cannot read the file", strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    close(fd);
    if (S_ISDIR(st.st_mode)) {
      char msg[96];
      snprintf(msg, sizeof msg, "is a directory, not a %s", what);
      return read_fail(diag, ISO_EIO, msg, NULL);
    }
    return read_fail(diag, ISO_EIO, "not a regular file", NULL);
  }
  if ((unsigned long long)st.st_size > ISO_PROBLEM_MAX_BYTES) {
    close(fd);
    return read_fail(diag, ISO_EPARSE, "the file is larger than the 64 MiB limit", NULL);
  }
  size_t size = (size_t)st.st_size;
  iso_status rs = iso__read_all(fd, size, text, len);
  close(fd);
  if (rs == ISO_ENOMEM)
    return read_fail(diag, ISO_ENOMEM, "out of memory reading the file", NULL);
  if (rs != ISO_OK || *len != size) {
    free(*text);
    *text = NULL;
    *len = 0;
    return read_fail(diag, ISO_EIO, "cannot read the file (it changed while read?)", NULL);
  }
  return ISO_OK;
}

iso_status iso__check_text(const char *text, size_t len, iso_diag *diag)
{
  if (len > ISO_PROBLEM_MAX_BYTES)
    return read_fail(diag, ISO_EPARSE, "the file is larger than the 64 MiB limit", NULL);
  /* Binary data: a NUL byte anywhere.  Reports its line and column. */
  const char *z = memchr(text, '\0', len);
  if (!z)
    return ISO_OK;
  int line = 1, col = 1;
  for (const char *p = text; p < z; p++) {
    if (*p == '\n') {
      line++;
      col = 1;
    } else {
      col++;
    }
  }
  read_fail(diag, ISO_EPARSE, "the file holds binary data (a NUL byte); expected YAML text", NULL);
  diag->line = line;
  diag->column = col;
  return ISO_EPARSE;
}

void iso__diag_sanitize(iso_diag *diag)
{
  char out[sizeof diag->message];
  size_t o = 0;
  for (const unsigned char *p = (const unsigned char *)diag->message; *p && o + 5 < sizeof out;
       p++) {
    if (*p < 0x20 || *p == 0x7f)
      o += (size_t)snprintf(out + o, sizeof out - o, "\\x%02x", *p);
    else
      out[o++] = (char)*p;
  }
  out[o] = '\0';
  memcpy(diag->message, out, o + 1);
}

static int cmp_name_ref(const void *a, const void *b)
{
  const iso_name_ref *x = a, *y = b;
  int s = strcmp(x->name, y->name);
  if (s)
    return s;
  return x->index < y->index ? -1 : x->index > y->index;
}

const iso_name_ref *iso__find_duplicate(iso_name_ref *refs, size_t n,
                                        const iso_name_ref **first)
{
  if (n < 2)
    return NULL;
  qsort(refs, n, sizeof *refs, cmp_name_ref);
  const iso_name_ref *dup = NULL;
  size_t run = 0; /* where the current run of one name starts */
  for (size_t i = 1; i < n; i++) {
    if (strcmp(refs[i].name, refs[run].name) != 0) {
      run = i;
    } else if (i == run + 1 && (!dup || refs[i].index < dup->index)) {
      dup = &refs[i]; /* the second use of this name */
      *first = &refs[run];
    }
  }
  return dup;
}
