/*
 * cli_util.c - diagnostics, option parsing and JSON writing for the CLI.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_print_diag(const iso_diag *d)
{
  fprintf(stderr, "%s:%d:%d: error: %s\n", d->file, d->line, d->column, d->message);
}

int cli_load(const char *path, iso_problem **out)
{
  iso_diag d;
  iso_status st = iso_problem_load(path, out, &d);
  if (st != ISO_OK) {
    cli_print_diag(&d);
    return st == ISO_ENOMEM ? CLI_FAILED : CLI_BAD_INPUT;
  }
  return CLI_OK;
}

int cli_usage_error(const char *cmd, const char *fmt, ...)
{
  va_list ap;
  fprintf(stderr, "isolayout %s: error: ", cmd);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fprintf(stderr, "\n(see 'isolayout help')\n");
  return CLI_BAD_INPUT;
}

int cli_parse_double(const char *s, double *out)
{
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end || errno || !isfinite(v))
    return -1;
  *out = v;
  return 0;
}

int cli_parse_size(const char *s, size_t *out)
{
  char *end;
  errno = 0;
  if (*s == '-')
    return -1;
  unsigned long long v = strtoull(s, &end, 10);
  if (end == s || *end || errno)
    return -1;
  *out = (size_t)v;
  return 0;
}

int cli_parse_point(const char *s, double v[3])
{
  char buf[256];
  if (strlen(s) >= sizeof buf)
    return -1;
  strcpy(buf, s);
  char *save = NULL, *tok = strtok_r(buf, ",", &save);
  for (int i = 0; i < 3; i++) {
    if (!tok || cli_parse_double(tok, &v[i]))
      return -1;
    tok = strtok_r(NULL, ",", &save);
  }
  return tok ? -1 : 0;
}

/* The report's JSON writers (isolayout/report.h): one escaping for every
 * JSON file and every --json output. */
void cli_json_string(FILE *f, const char *s) { iso_report_json_string(f, s); }

void cli_json_number(FILE *f, double v) { iso_report_json_number(f, v); }

void cli_json_array(FILE *f, const double *v, size_t n) { iso_report_json_array(f, v, n); }

void cli_warn_sanity(const char *path, const iso_model *m, const iso_modes *r, iso_sanity *s)
{
  iso_sanity_check(m, r, s);
  for (int i = 0; i < s->n; i++)
    fprintf(stderr, "%s: warning: %s\n", path, s->text[i]);
}

void cli_json_warnings(FILE *f, const iso_sanity *s)
{
  fprintf(f, ", \"warnings\": [");
  for (int i = 0; i < s->n; i++) {
    fputs(i ? ", " : "", f);
    cli_json_string(f, s->text[i]);
  }
  fputc(']', f);
}

void cli_warn_rigid(const char *path, const iso_modes *r)
{
  if (r->n_rigid > 0)
    fprintf(stderr,
            "%s: warning: %d rigid-body mode%s at 0 Hz: the isolators leave %s "
            "unrestrained\n",
            path, r->n_rigid, r->n_rigid > 1 ? "s" : "",
            r->n_rigid > 1 ? "some degrees of freedom" : "a degree of freedom");
}

void cli_default_out(const char *path, const char *suffix, char *buf, size_t n)
{
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  const char *dot = strrchr(base, '.');
  size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
  snprintf(buf, n, "%.*s%s", (int)len, base, suffix);
}

int cli_open_outdir(const char *cmd, const char *dir, unsigned flags, iso_outdir **od)
{
  char msg[1600];
  iso_status st = iso_outdir_open(dir, flags, od, msg, sizeof msg);
  if (st == ISO_OK)
    return CLI_OK;
  fprintf(stderr, "isolayout %s: error: %s\n", cmd, msg[0] ? msg : iso_strerror(st));
  return st == ISO_EIO || st == ISO_ENOMEM ? CLI_FAILED : CLI_BAD_INPUT;
}

int cli_close_outdir(const char *cmd, iso_outdir *od, int ok)
{
  if (!od)
    return CLI_OK;
  char msg[1600];
  iso_status st = iso_outdir_close(od, ok, msg, sizeof msg);
  if (st == ISO_OK)
    return CLI_OK;
  fprintf(stderr, "isolayout %s: error: %s\n", cmd, msg);
  return CLI_FAILED;
}
