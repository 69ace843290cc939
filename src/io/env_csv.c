/*
 * env_csv.c - a time-history environment's samples: the CSV file a
 * `file:` names (time in s, acceleration in G; a byte-order mark, blank
 * lines, `#` comments and a first line with no number, the header, are
 * passed over) and the checks every sample passes, from a CSV or from
 * inline `samples:` (environment_read.c).
 *
 * Each error names the CSV as the problem file wrote it, the resolved path
 * when it differs, and the CSV's line, at the position of the `file:`
 * value.  Only regular files up to the problem file's size limit are read;
 * a FIFO or a device never blocks the open.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "env_read_int.h"

int iso__env_sample_usable(double g_len, double t0, double t_prev, double t, double a, size_t i)
{
  if (!isfinite(a * g_len))
    return 1;
  if (i > 0 && !isfinite(t - t_prev))
    return 2;
  if (i > 0 && !isfinite(t - t0))
    return 3;
  return 0;
}

static int is_blank(char ch) { return ch == ' ' || ch == '\t'; }

static void trim(const char **s, const char **e)
{
  while (*s < *e && is_blank(**s))
    ++*s;
  while (*e > *s && is_blank((*e)[-1]))
    --*e;
}

/* 0: a finite number; 1: not a number; 2: NaN or infinite; 3: overflows.
 * The text is followed by a character that cannot continue a number (a
 * comma, blank, line end or the buffer's NUL), so strtod stops inside it. */
static int parse_field(const char *s, const char *e, double *out)
{
  if (s == e)
    return 1;
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end != e)
    return 1;
  if (isnan(v))
    return 2;
  if (isinf(v))
    return errno == ERANGE ? 3 : 2;
  if (errno == ERANGE && fabs(v) > 1)
    return 3;
  *out = v;
  return 0;
}

static int grow(iso_pctx *c, const ynode *at, const char *shown, size_t *cap, double **t,
                double **a)
{
  size_t nc = *cap ? 2 * *cap : 1024;
  if (nc > ENV_MAX_SAMPLES)
    nc = ENV_MAX_SAMPLES;
  double *p = realloc(*t, nc * sizeof *p);
  if (!p)
    return iso__poom(c, at, "out of memory reading the time history '%s'", shown);
  *t = p;
  p = realloc(*a, nc * sizeof *p);
  if (!p)
    return iso__poom(c, at, "out of memory reading the time history '%s'", shown);
  *a = p;
  *cap = nc;
  return 0;
}

/* Splits the line [s, e) at its first comma into two trimmed fields f and
 * parses each (v, with parse_field's status in st); returns the number of
 * comma-separated fields on the line. */
static size_t csv_fields(const char *s, const char *e, const char *f[2][2], double v[2],
                         int st[2])
{
  const char *comma = memchr(s, ',', (size_t)(e - s));
  f[0][0] = s;
  f[0][1] = comma ? comma : e;
  f[1][0] = comma ? comma + 1 : e;
  f[1][1] = e;
  size_t nfields = 1;
  for (const char *q = s; q < e; q++)
    nfields += *q == ',';
  for (int k = 0; k < 2; k++) {
    trim(&f[k][0], &f[k][1]);
    st[k] = parse_field(f[k][0], f[k][1], &v[k]);
  }
  return nfields;
}

/* Whether any comma-separated field of the line [s, e) is a number (or
 * tries to be one); a first line with none is the header. */
static int line_numeric(const char *s, const char *e)
{
  int numeric = 0;
  const char *q = s;
  while (!numeric && q <= e) {
    const char *r = memchr(q, ',', (size_t)(e - q));
    const char *fs = q, *fe = r ? r : e;
    double dummy;
    trim(&fs, &fe);
    numeric = parse_field(fs, fe, &dummy) != 1;
    q = fe + 1;
    if (!r)
      break;
  }
  return numeric;
}

/* The diagnostic for the first field that is not a finite number, time
 * before acceleration; -1 after it, 0 when both are numbers. */
static int check_fields(iso_pctx *c, const ynode *at, const char *shown, int line,
                        const char *f[2][2], const int st[2])
{
  static const char *const names[2] = {"time", "acceleration"};
  for (int k = 0; k < 2; k++) {
    int len = (int)(f[k][1] - f[k][0]);
    if (len > 40)
      len = 40;
    if (st[k] == 1 && f[k][0] == f[k][1])
      iso__pfail(c, at, "%s line %d: the %s field is empty", shown, line, names[k]);
    else if (st[k] == 1)
      iso__pfail(c, at, "%s line %d: %s '%.*s' is not a number", shown, line, names[k], len,
                 f[k][0]);
    else if (st[k] == 2)
      iso__pfail(c, at, "%s line %d: %s %.*s is not finite (NaN and infinity are not "
                        "allowed)",
                 shown, line, names[k], len, f[k][0]);
    else if (st[k] == 3)
      iso__pfail(c, at, "%s line %d: %s %.*s is out of range", shown, line, names[k], len,
                 f[k][0]);
    if (st[k])
      return -1;
  }
  return 0;
}

/* Whether sample n, (v[0] s, v[1] G) written as f, may follow t[0..n): its
 * time after the previous one (written prev, prev_len chars), within the
 * sample limit, and usable in SI (iso__env_sample_usable). */
static int check_sample(iso_pctx *c, const ynode *at, const char *shown, int line,
                        const char *f[2][2], const double v[2], const double *t, size_t n,
                        const char *prev, int prev_len, double g_len)
{
  int tlen = (int)(f[0][1] - f[0][0]);
  if (tlen > 40)
    tlen = 40;
  if (n > 0 && !(v[0] > t[n - 1]))
    return iso__pfail(c, at, "%s line %d: time %.*s is not after the previous %.*s", shown,
                      line, tlen, f[0][0], prev_len, prev);
  if (n == ENV_MAX_SAMPLES)
    return iso__pfail(c, at, "%s line %d: more than %zu samples (the limit of a time history)",
                      shown, line, ENV_MAX_SAMPLES);
  int bad = iso__env_sample_usable(g_len, n ? t[0] : v[0], n ? t[n - 1] : v[0], v[0], v[1], n);
  if (bad == 1) {
    int alen = (int)(f[1][1] - f[1][0]);
    return iso__pfail(c, at, "%s line %d: acceleration %.*s G overflows when multiplied by G "
                             "(%g)",
                      shown, line, alen > 40 ? 40 : alen, f[1][0], g_len);
  }
  if (bad == 2)
    return iso__pfail(c, at, "%s line %d: the time step from %.*s to %.*s s overflows", shown,
                      line, prev_len, prev, tlen, f[0][0]);
  if (bad)
    return iso__pfail(c, at, "%s line %d: the record's span from its first time, %g s, to %.*s "
                             "s overflows",
                      shown, line, t[0], tlen, f[0][0]);
  return 0;
}

/* Parses buf[0..size) (buf[size] == '\0') into env's samples. */
static int parse_csv(iso_pctx *c, const ynode *at, const char *shown, const char *buf,
                     size_t size, double g_len, iso_environment *env)
{
  const char *p = buf, *end = buf + size;
  if (size >= 3 && memcmp(p, "\xef\xbb\xbf", 3) == 0) /* a UTF-8 byte-order mark */
    p += 3;
  size_t n = 0, cap = 0;
  double *t = NULL, *a = NULL;
  const char *prev = NULL; /* the previous time's text */
  int prev_len = 0;
  int line = 0, content = 0, rc = -1;
  while (p < end) {
    /* The next line, trimmed; blank lines and comments are skipped. */
    line++;
    const char *eol = memchr(p, '\n', (size_t)(end - p));
    const char *s = p, *e = eol ? eol : end;
    p = eol ? eol + 1 : end;
    if (e > s && e[-1] == '\r')
      e--;
    trim(&s, &e);
    if (s == e || *s == '#')
      continue;
    if (memchr(s, '\0', (size_t)(e - s))) {
      iso__pfail(c, at, "%s line %d: binary data (a NUL byte); expected CSV text", shown, line);
      goto done;
    }
    /* Its fields; a first line with no number in it is the header. */
    const char *f[2][2];
    double v[2] = {0, 0};
    int st[2];
    size_t nfields = csv_fields(s, e, f, v, st);
    if (!content++ && st[0] == 1 && (nfields < 2 || st[1] == 1) && !line_numeric(s, e))
      continue;
    if (nfields != 2) {
      iso__pfail(c, at, "%s line %d: expected 2 comma-separated fields (time, acceleration), "
                        "got %zu",
                 shown, line, nfields);
      goto done;
    }
    /* Two numbers, making a sample that may follow the last. */
    if (check_fields(c, at, shown, line, f, st) ||
        check_sample(c, at, shown, line, f, v, t, n, prev, prev_len, g_len))
      goto done;
    if (n == cap && grow(c, at, shown, &cap, &t, &a))
      goto done;
    t[n] = v[0];
    a[n] = v[1];
    n++;
    prev = f[0][0];
    prev_len = (int)(f[0][1] - f[0][0]);
    if (prev_len > 40)
      prev_len = 40;
  }
  if (n < 2) {
    iso__pfail(c, at, "%s: a time history needs at least 2 samples (time, acceleration), got %zu",
               shown, n);
    goto done;
  }
  env->n = n;
  env->t_s = t;
  env->value = a;
  t = a = NULL;
  rc = 0;
done:
  free(t);
  free(a);
  return rc;
}

int iso__env_read_csv(iso_pctx *c, const ynode *at, const char *shown, const char *path,
                         double g_len, iso_environment *env)
{
  char where[1200] = "";
  if (strcmp(shown, path) != 0)
    snprintf(where, sizeof where, " (%s)", path);
  /* O_NONBLOCK: a FIFO or device must not hang the open; only regular files
   * are read. */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    return iso__pfail(c, at, "cannot open the time history '%s'%s: %s", shown, where,
                      strerror(errno));
  struct stat st;
  if (fstat(fd, &st) != 0) {
    int err = errno;
    close(fd);
    return iso__pfail(c, at, "cannot read the time history '%s'%s: %s", shown, where,
                      strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    close(fd);
    return iso__pfail(c, at, "the time history '%s'%s is %s", shown, where,
                      S_ISDIR(st.st_mode) ? "a directory, not a CSV file"
                                          : "not a regular file");
  }
  if ((unsigned long long)st.st_size > ISO_PROBLEM_MAX_BYTES) {
    close(fd);
    return iso__pfail(c, at, "the time history '%s'%s is larger than the 64 MiB limit", shown,
                      where);
  }
  size_t size = (size_t)st.st_size;
  char *buf = malloc(size + 1);
  if (!buf) {
    close(fd);
    return iso__poom(c, at, "out of memory reading the time history '%s'", shown);
  }
  size_t got = 0;
  int err = 0;
  while (got < size) {
    ssize_t k = read(fd, buf + got, size - got);
    if (k < 0 && errno == EINTR)
      continue;
    if (k < 0)
      err = errno;
    if (k <= 0)
      break;
    got += (size_t)k;
  }
  close(fd);
  if (got != size) {
    free(buf);
    if (err)
      return iso__pfail(c, at, "cannot read the time history '%s'%s: %s", shown, where,
                        strerror(err));
    return iso__pfail(c, at, "cannot read the time history '%s'%s (it changed while read?)",
                      shown, where);
  }
  buf[size] = '\0';
  int rc = parse_csv(c, at, shown, buf, size, g_len, env);
  free(buf);
  return rc;
}
