/*
 * sweep_table.c - a sweep's results.csv read back into a table
 * (sweep_report_int.h): RFC 4180 fields, the header's columns (case,
 * outcome, reason, then the numbers: parameters before f1), one row per
 * case with an empty numeric cell as NaN.  Reading it back, not keeping
 * the run's rows, lets a report be made again and lets a baseline be any
 * earlier run's directory.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sweep_report_int.h"
#include "util_int.h"

void iso__sweep_table_free(iso__sweep_table *t)
{
  for (size_t c = 0; t->names && c < t->n_cols; c++)
    free(t->names[c]);
  free(t->names);
  for (size_t r = 0; t->reason && r < t->n_rows; r++)
    free(t->reason[r]);
  free(t->reason);
  free(t->idx);
  free(t->outcome);
  free(t->v);
  memset(t, 0, sizeof *t);
}


/* One CSV field at *p (RFC 4180 quoting) into out[cap] (cut to fit).
 * Advances *p past the field and its comma; returns 1 when the row ends
 * after it (newline or end of text), 0 when another field follows. */
static int csv_field(const char **p, const char *end, char *out, size_t cap)
{
  const char *s = *p;
  size_t n = 0;
  if (s < end && *s == '"') {
    s++;
    while (s < end) {
      if (*s == '"') {
        if (s + 1 < end && s[1] == '"') {
          if (n + 1 < cap)
            out[n++] = '"';
          s += 2;
          continue;
        }
        s++;
        break;
      }
      if (n + 1 < cap)
        out[n++] = *s;
      s++;
    }
  }
  while (s < end && *s != ',' && *s != '\n') {
    if (n + 1 < cap && *s != '\r')
      out[n++] = *s;
    s++;
  }
  out[n] = '\0';
  int last = s >= end || *s == '\n';
  *p = s < end ? s + 1 : s;
  return last;
}

/* The whole file at path (util_int.h's read), or NULL with errno set:
 * a directory is EISDIR, another file that is not a regular one EINVAL. */
static char *read_file(const char *path, size_t *len)
{
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return NULL;
  struct stat sb;
  char *text = NULL;
  int err = 0;
  if (fstat(fd, &sb) != 0)
    err = errno;
  else if (!S_ISREG(sb.st_mode))
    err = S_ISDIR(sb.st_mode) ? EISDIR : EINVAL;
  else {
    iso_status st = iso__read_all(fd, (size_t)sb.st_size, &text, len);
    err = st == ISO_OK ? 0 : st == ISO_ENOMEM ? ENOMEM : errno;
  }
  close(fd);
  errno = err;
  return text;
}

#define FIELD_MAX 4096 /* bytes of one CSV field kept (longer ones are cut) */

/* The header row at *p: the column names into t->names.  ISO_OK or
 * ISO_ENOMEM. */
static iso_status read_header(const char **p, const char *end, iso__sweep_table *t, char *field)
{
  size_t cap = 16;
  t->names = malloc(cap * sizeof *t->names);
  if (!t->names)
    return ISO_ENOMEM;
  for (int last = 0; !last && *p < end;) {
    last = csv_field(p, end, field, FIELD_MAX);
    if (t->n_cols == cap) {
      char **q = realloc(t->names, 2 * cap * sizeof *q);
      if (!q)
        return ISO_ENOMEM;
      t->names = q;
      cap *= 2;
    }
    if (!(t->names[t->n_cols] = iso__strdup(field)))
      return ISO_ENOMEM;
    t->n_cols++;
  }
  return ISO_OK;
}

/* A sweep's header starts case, outcome, reason and has a number after
 * them; the parameters are the numeric columns before f1.  1 when it is
 * one (n_num and n_param set), else 0. */
static int header_columns(iso__sweep_table *t)
{
  if (t->n_cols < 4 || strcmp(t->names[0], "case") || strcmp(t->names[1], "outcome") ||
      strcmp(t->names[2], "reason"))
    return 0;
  t->n_num = t->n_cols - 3;
  t->n_param = t->n_num;
  for (size_t c = 3; c < t->n_cols; c++)
    if (!strcmp(t->names[c], "f1")) {
      t->n_param = c - 3;
      break;
    }
  return 1;
}

/* Room for the rows of the text [p, end): one per line, a last line
 * without its newline included; OUT: *n_rows, their count.  ISO_OK or
 * ISO_ENOMEM. */
static iso_status alloc_rows(iso__sweep_table *t, const char *p, const char *end, size_t *n_rows)
{
  size_t rows = 0;
  for (const char *q = p; q < end; q++)
    rows += *q == '\n';
  if (end > p && end[-1] != '\n')
    rows++;
  t->idx = malloc((rows ? rows : 1) * sizeof *t->idx);
  t->outcome = malloc(rows ? rows : 1);
  t->reason = calloc(rows ? rows : 1, sizeof *t->reason);
  t->v = malloc((rows ? rows : 1) * (t->n_num ? t->n_num : 1) * sizeof *t->v);
  *n_rows = rows;
  return !t->idx || !t->outcome || !t->reason || !t->v ? ISO_ENOMEM : ISO_OK;
}

/* 0 ok, 1 unmet, 2 failed; -1 for any other text. */
static int outcome_code(const char *s)
{
  return !strcmp(s, "ok") ? 0 : !strcmp(s, "unmet") ? 1 : !strcmp(s, "failed") ? 2 : -1;
}

/* Row r from *p: its case index, outcome, reason and numbers.  ISO_OK;
 * ISO_EPARSE when its fields do not match the header (a bad index or
 * outcome, too few or too many fields); ISO_ENOMEM. */
static iso_status read_row(const char **p, const char *end, iso__sweep_table *t, size_t r,
                           char *field)
{
  int last = 0;
  size_t c = 0;
  char *e;
  for (; !last && *p < end; c++) {
    last = csv_field(p, end, field, FIELD_MAX);
    if (c == 0) {
      t->idx[r] = (size_t)strtoull(field, &e, 10);
      if (e == field || *e)
        break;
    } else if (c == 1) {
      int o = outcome_code(field);
      if (o < 0)
        break;
      t->outcome[r] = (unsigned char)o;
    } else if (c == 2) {
      if (field[0] && !(t->reason[r] = iso__strdup(field)))
        return ISO_ENOMEM;
    } else if (c < t->n_cols) {
      double v = strtod(field, &e);
      t->v[r * t->n_num + (c - 3)] = field[0] && !*e ? v : NAN;
    }
  }
  return c == t->n_cols && last ? ISO_OK : ISO_EPARSE;
}

/* DIR/results.csv into t: read the file, its header, room for the rows,
 * then each row. */
iso_status iso__sweep_table_load(const char *dir, iso__sweep_table *t, char *msg, size_t msz)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/results.csv", dir);
  memset(t, 0, sizeof *t);
  size_t len = 0;
  char *text = read_file(path, &len);
  if (!text) {
    int err = errno;
    snprintf(msg, msz, "cannot read %s: %s", path, strerror(err));
    return err == ENOENT || err == ENOTDIR ? ISO_ENOTFOUND : err == ENOMEM ? ISO_ENOMEM : ISO_EIO;
  }
  iso_status st = ISO_ENOMEM;
  const char *p = text, *end = text + len;
  char *field = malloc(FIELD_MAX);
  if (!field || (st = read_header(&p, end, t, field)) != ISO_OK)
    goto done;
  if (!header_columns(t)) {
    st = ISO_EPARSE;
    snprintf(msg, msz, "%s is not a sweep's results (header)", path);
    goto done;
  }
  size_t rows;
  if ((st = alloc_rows(t, p, end, &rows)) != ISO_OK)
    goto done;
  while (p < end && t->n_rows < rows) {
    size_t r = t->n_rows;
    if ((st = read_row(&p, end, t, r, field)) == ISO_EPARSE) {
      snprintf(msg, msz, "%s: row %zu does not match the header", path, r + 1);
      t->n_rows = r + 1; /* free its reason too */
    }
    if (st != ISO_OK)
      goto done;
    t->n_rows++;
  }
  st = ISO_OK;
done:
  if (st == ISO_ENOMEM)
    snprintf(msg, msz, "out of memory reading %s", path);
  free(field);
  free(text);
  if (st != ISO_OK)
    iso__sweep_table_free(t);
  return st;
}

size_t iso__sweep_column(const iso__sweep_table *t, const char *name)
{
  for (size_t c = 3; c < t->n_cols; c++)
    if (!strcmp(t->names[c], name))
      return c - 3;
  return (size_t)-1;
}

/* Markdown table text: '|' escaped, control bytes as spaces. */
void iso__md_cell(FILE *f, const char *s)
{
  for (; s && *s; s++) {
    if (*s == '|')
      fputs("\\|", f);
    else
      fputc((unsigned char)*s < 0x20 ? ' ' : *s, f);
  }
}
