/*
 * cmd_frf.c - `isolayout frf`: acceleration transmissibility for base
 * excitation along one axis, at the CG and at points on the body.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

#define MAX_POINTS 16

typedef struct frf_opts {
  const char *path;
  int input; /* 0..2 */
  double fmin, fmax;
  size_t points;
  size_t n_at;
  double at[MAX_POINTS][3]; /* model frame */
  int csv, json;
} frf_opts;

/* Output channel c: 0..5 CG DOFs, then 3 translations per point. */
typedef struct frf_data {
  size_t n_freq, n_chan;
  double *f;   /* [n_freq] */
  double *mag; /* [n_chan][n_freq] */
  double *ph;  /* [n_chan][n_freq], degrees */
} frf_data;

static int parse_opts(int argc, char **argv, frf_opts *o)
{
  memset(o, 0, sizeof *o);
  o->input = -1;
  o->fmin = 1;
  o->fmax = 2000;
  o->points = 400;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--csv"))
      o->csv = 1;
    else if (!strcmp(a, "--json"))
      o->json = 1;
    else if (!strcmp(a, "--input") || !strcmp(a, "--fmin") || !strcmp(a, "--fmax") ||
             !strcmp(a, "--points") || !strcmp(a, "--at")) {
      if (!v)
        return cli_usage_error("frf", "%s needs a value", a);
      i++;
      if (!strcmp(a, "--input")) {
        int d = iso_dof_from_name(v);
        if (d > 2)
          return cli_usage_error("frf", "--input must be x, y or z, got '%s'", v);
        o->input = d;
      } else if (!strcmp(a, "--fmin") && (cli_parse_double(v, &o->fmin) || o->fmin <= 0)) {
        return cli_usage_error("frf", "--fmin must be a frequency > 0, got '%s'", v);
      } else if (!strcmp(a, "--fmax") && cli_parse_double(v, &o->fmax)) {
        return cli_usage_error("frf", "--fmax must be a frequency, got '%s'", v);
      } else if (!strcmp(a, "--points") &&
                 (cli_parse_size(v, &o->points) || o->points < 2 || o->points > 1000000)) {
        return cli_usage_error("frf", "--points must be an integer in [2, 1000000], got '%s'", v);
      } else if (!strcmp(a, "--at")) {
        if (o->n_at == MAX_POINTS)
          return cli_usage_error("frf", "at most %d --at points", MAX_POINTS);
        if (cli_parse_point(v, o->at[o->n_at]))
          return cli_usage_error("frf", "--at must be X,Y,Z, got '%s'", v);
        o->n_at++;
      }
    } else if (a[0] == '-' && a[1]) {
      return cli_usage_error("frf", "unknown option '%s'", a);
    } else if (o->path) {
      return cli_usage_error("frf", "more than one FILE");
    } else {
      o->path = a;
    }
  }
  if (!o->path)
    return cli_usage_error("frf", "missing FILE");
  if (o->input < 0)
    return cli_usage_error("frf", "missing --input x|y|z");
  if (!(o->fmax > o->fmin))
    return cli_usage_error("frf", "--fmax must be above --fmin");
  if (o->csv && o->json)
    return cli_usage_error("frf", "--csv and --json exclude each other");
  return CLI_OK;
}

static void data_free(frf_data *d)
{
  free(d->f);
  free(d->mag);
  free(d->ph);
}

static void chan_name(size_t c, char *buf, size_t n);

/* The grid and every channel; CLI_OK, or the exit status after the message
 * (out of memory, or a value that is not finite: never printed as a
 * result). */
static int compute(const frf_opts *o, const iso_model *m, const iso_modes *r,
                   const double zeta[6], frf_data *d)
{
  d->n_freq = o->points;
  d->n_chan = 6 + 3 * o->n_at;
  d->f = malloc(d->n_freq * sizeof *d->f);
  d->mag = malloc(d->n_freq * d->n_chan * sizeof *d->mag);
  d->ph = malloc(d->n_freq * d->n_chan * sizeof *d->ph);
  if (!d->f || !d->mag || !d->ph) {
    fprintf(stderr, "isolayout frf: error: out of memory\n");
    return CLI_FAILED;
  }
  double cg[3];
  iso_model_get_cg(m, cg);
  /* A range wider than DBL_MAX (1e-3 to 1e306 Hz) is stepped in ln f. */
  double ratio = o->fmax / o->fmin;
  int wide = !(ratio <= DBL_MAX);
  double lr = wide ? log(o->fmax) - log(o->fmin) : log(ratio), lf0 = log(o->fmin);
  for (size_t i = 0; i < d->n_freq; i++) {
    double t = (double)i / (double)(d->n_freq - 1);
    double f = wide ? exp(lf0 + lr * t) : o->fmin * exp(lr * t);
    if (i == 0)
      f = o->fmin;
    if (i == d->n_freq - 1 || !(f <= o->fmax))
      f = o->fmax;
    d->f[i] = f;
    double re[6], im[6];
    iso_status st = iso_transmissibility(r, zeta, o->input, f, re, im);
    if (st) {
      fprintf(stderr, "%s:1:1: error: the transmissibility at %g Hz: %s%s\n", o->path, f,
              iso_strerror(st),
              st == ISO_ENONFINITE ? " (an undamped mode at that frequency, or an overflow)"
                                   : "");
      return CLI_FAILED;
    }
    for (size_t c = 0; c < 6; c++) {
      d->mag[c * d->n_freq + i] = hypot(re[c], im[c]);
      d->ph[c * d->n_freq + i] = atan2(im[c], re[c]) * 180.0 / 3.14159265358979323846;
    }
    for (size_t p = 0; p < o->n_at; p++) {
      double off[3] = {o->at[p][0] - cg[0], o->at[p][1] - cg[1], o->at[p][2] - cg[2]};
      double pr[3], pi[3];
      iso_point_motion(re, off, pr);
      iso_point_motion(im, off, pi);
      for (size_t k = 0; k < 3; k++) {
        size_t c = 6 + 3 * p + k;
        d->mag[c * d->n_freq + i] = hypot(pr[k], pi[k]);
        d->ph[c * d->n_freq + i] = atan2(pi[k], pr[k]) * 180.0 / 3.14159265358979323846;
      }
    }
    for (size_t c = 0; c < d->n_chan; c++)
      if (!isfinite(d->mag[c * d->n_freq + i]) || !isfinite(d->ph[c * d->n_freq + i])) {
        char name[32];
        chan_name(c, name, sizeof name);
        fprintf(stderr,
                "%s:1:1: error: |T| of %s at %g Hz is not finite: it overflows double "
                "precision%s\n",
                o->path, name, f, c >= 6 ? " (is the --at point that far from the CG?)" : "");
        return CLI_FAILED;
      }
  }
  return CLI_OK;
}

static void chan_name(size_t c, char *buf, size_t n)
{
  if (c < 6)
    snprintf(buf, n, "%s", iso_dof_name((int)c));
  else
    snprintf(buf, n, "p%zu_%s", (c - 6) / 3 + 1, iso_dof_name((int)((c - 6) % 3)));
}

/* Peaks: interior local maxima of the sampled magnitude, above 1e-6 of the
 * channel's largest value (smaller ones are rounding noise). */
static void print_peaks(const frf_data *d)
{
  printf("\nPeaks (local maxima of |T| on the frequency grid)\n");
  printf("%10s %12s %14s\n", "output", "f (Hz)", "|T|");
  for (size_t c = 0; c < d->n_chan; c++) {
    const double *m = d->mag + c * d->n_freq;
    double top = 0;
    for (size_t i = 0; i < d->n_freq; i++)
      if (m[i] > top)
        top = m[i];
    char name[32];
    chan_name(c, name, sizeof name);
    for (size_t i = 1; i + 1 < d->n_freq; i++)
      if (m[i] > m[i - 1] && m[i] >= m[i + 1] && m[i] > 1e-6 * top) {
        /* 4 decimals, or %g once that would pass the column (f > 1e6 Hz). */
        if (d->f[i] < 1e6)
          printf("%10s %12.4f %14.6g\n", name, d->f[i], m[i]);
        else
          printf("%10s %12.7g %14.6g\n", name, d->f[i], m[i]);
      }
  }
}

static void print_text(const frf_opts *o, const iso_model *m, const frf_data *d)
{
  iso_units u = iso_model_units(m);
  printf("Acceleration transmissibility, base input along %s\n", iso_dof_name(o->input));
  printf("translations in G/G; rotations in rad/s^2 per %s/s^2 of input (rad/%s)\n",
         iso_units_length(u), iso_units_length(u));
  for (size_t p = 0; p < o->n_at; p++)
    printf("p%zu = (%g, %g, %g) %s\n", p + 1, o->at[p][0], o->at[p][1], o->at[p][2],
           iso_units_length(u));
  printf("%12s", "f (Hz)");
  for (size_t c = 0; c < d->n_chan; c++) {
    char name[32];
    chan_name(c, name, sizeof name);
    printf(" %12s", name);
  }
  printf("\n");
  for (size_t i = 0; i < d->n_freq; i++) {
    printf("%12.5g", d->f[i]);
    for (size_t c = 0; c < d->n_chan; c++)
      printf(" %12.5g", d->mag[c * d->n_freq + i]);
    printf("\n");
  }
  print_peaks(d);
}

static void print_csv(const frf_data *d)
{
  printf("frequency_hz");
  for (size_t c = 0; c < d->n_chan; c++) {
    char name[32];
    chan_name(c, name, sizeof name);
    printf(",%s_mag,%s_phase_deg", name, name);
  }
  printf("\n");
  for (size_t i = 0; i < d->n_freq; i++) {
    printf("%.17g", d->f[i]);
    for (size_t c = 0; c < d->n_chan; c++)
      printf(",%.17g,%.17g", d->mag[c * d->n_freq + i], d->ph[c * d->n_freq + i]);
    printf("\n");
  }
}

static void print_json(const frf_opts *o, const iso_model *m, const frf_data *d)
{
  printf("{\"input\": \"%s\", \"units\": ", iso_dof_name(o->input));
  cli_json_string(stdout, iso_units_name(iso_model_units(m)));
  printf(", \"frequency_hz\": ");
  cli_json_array(stdout, d->f, d->n_freq);
  const char *blocks[2] = {"transmissibility", "phase_deg"};
  for (int b = 0; b < 2; b++) {
    const double *src = b ? d->ph : d->mag;
    printf(", \"%s\": {", blocks[b]);
    for (size_t c = 0; c < 6; c++) {
      printf("%s\"%s\": ", c ? ", " : "", iso_dof_name((int)c));
      cli_json_array(stdout, src + c * d->n_freq, d->n_freq);
    }
    printf("}");
  }
  printf(", \"points\": [");
  for (size_t p = 0; p < o->n_at; p++) {
    printf("%s{\"at\": ", p ? ", " : "");
    cli_json_array(stdout, o->at[p], 3);
    for (int b = 0; b < 2; b++) {
      const double *src = b ? d->ph : d->mag;
      printf(", \"%s\": {", blocks[b]);
      for (size_t k = 0; k < 3; k++) {
        printf("%s\"%s\": ", k ? ", " : "", iso_dof_name((int)k));
        cli_json_array(stdout, src + (6 + 3 * p + k) * d->n_freq, d->n_freq);
      }
      printf("}");
    }
    printf("}");
  }
  printf("]}\n");
}

int cmd_frf(int argc, char **argv)
{
  frf_opts o;
  int rc = parse_opts(argc, argv, &o);
  if (rc)
    return rc;
  iso_problem *p = NULL;
  int load_rc = cli_load(o.path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  const iso_model *m = iso_problem_model(p);
  double zeta[6];
  frf_data d = {0, 0, NULL, NULL, NULL};
  iso_modal_work *w = NULL;
  iso_modes r;
  if (iso_model_get_damping(m, zeta) != ISO_OK) {
    fprintf(stderr, "%s:1:1: error: frf needs a 'damping' section (ratio, Q or ratios)\n",
            o.path);
    rc = CLI_BAD_INPUT;
    goto done;
  }
  if (!(w = iso_modal_work_new())) {
    rc = CLI_FAILED;
    goto done;
  }
  iso_status st = iso_modal_solve(w, m, &r);
  if (st) {
    fprintf(stderr, "%s:1:1: error: modal solution failed: %s\n", o.path, iso_strerror(st));
    rc = st == ISO_EMASS || st == ISO_ERANGE ? CLI_BAD_INPUT : CLI_FAILED;
    goto done;
  }
  cli_warn_rigid(o.path, &r);
  if ((rc = compute(&o, m, &r, zeta, &d)) != CLI_OK)
    goto done;
  if (o.csv)
    print_csv(&d);
  else if (o.json)
    print_json(&o, m, &d);
  else
    print_text(&o, m, &d);
done:
  data_free(&d);
  iso_modal_work_free(w);
  iso_problem_free(p);
  return rc;
}
