/*
 * cmd_frf.c - `isolayout frf`: acceleration transmissibility for base
 * excitation along one axis (or the response per unit of a load on the
 * body: --input fx..mz, --load-at), at the CG and at points on the body,
 * and the forces into the structure: the total force and moment about the
 * CG and each isolator's force (model frame), per G of base input or per
 * unit load (for a unit force the total is the force transmissibility).
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

#define MAX_POINTS 16

typedef struct frf_opts {
  const char *path;
  int input; /* 0..2: base input axis; -1 with a load */
  int load;  /* 0..5: a unit load fx..mz on the body; -1 for base input */
  int has_load_at;
  int forces; /* the transmitted channels (always with a load; --forces for base input) */
  double load_at[3]; /* where the load acts (default the CG) */
  double fmin, fmax;
  size_t points;
  size_t n_at;
  double at[MAX_POINTS][3]; /* model frame */
  int csv, json;
} frf_opts;

/* A refined peak of one channel. */
typedef struct frf_peak {
  size_t chan;
  double f_hz, mag; /* golden-section maximum of |T| */
} frf_peak;

/* Output channel c: 0..5 CG DOFs, then 3 translations per point. */
typedef struct frf_data {
  size_t n_freq, n_chan;
  double *f;   /* [n_freq] */
  double *mag; /* [n_chan][n_freq] */
  double *ph;  /* [n_chan][n_freq], degrees */
  size_t n_peak;
  frf_peak *peak; /* [n_peak] */
} frf_data;

/* What T needs: the modes, zeta and, with loss factors, the hysteretic H. */
typedef struct frf_ctx {
  const frf_opts *o;
  const iso_model *m;
  const iso_modes *r;
  const double *zeta;
  const double (*H)[6]; /* NULL without loss factors */
  double cg[3];
  double *re, *im; /* [n_channels] scratch of chan_mag */
} frf_ctx;

/* Channels: 6 CG DOFs, 3 per point, 6 totals (force, moment), 3 per
 * isolator. */
static size_t n_channels(const frf_opts *o, const iso_model *m)
{
  return 6 + 3 * o->n_at + (o->forces ? 6 + 3 * iso_model_isolator_count(m) : 0);
}

static const char *const load_names[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

static int parse_opts(int argc, char **argv, frf_opts *o)
{
  memset(o, 0, sizeof *o);
  o->input = -1;
  o->load = -1;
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
    else if (!strcmp(a, "--forces"))
      o->forces = 1;
    else if (!strcmp(a, "--input") || !strcmp(a, "--fmin") || !strcmp(a, "--fmax") ||
             !strcmp(a, "--points") || !strcmp(a, "--at") || !strcmp(a, "--load-at")) {
      if (!v)
        return cli_usage_error("frf", "%s needs a value", a);
      i++;
      if (!strcmp(a, "--input")) {
        int d = iso_dof_from_name(v);
        for (int k = 0; k < 6; k++)
          if (!strcmp(v, load_names[k]))
            o->load = k;
        if (o->load < 0 && (d < 0 || d > 2))
          return cli_usage_error("frf", "--input must be x, y or z (base) or fx, fy, fz, mx, "
                                 "my, mz (a load), got '%s'", v);
        o->input = o->load < 0 ? d : -1;
      } else if (!strcmp(a, "--load-at")) {
        if (cli_parse_point(v, o->load_at))
          return cli_usage_error("frf", "--load-at must be X,Y,Z, got '%s'", v);
        o->has_load_at = 1;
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
  if (o->input < 0 && o->load < 0)
    return cli_usage_error("frf", "missing --input x|y|z|fx|fy|fz|mx|my|mz");
  if (o->load >= 0)
    o->forces = 1;
  if (o->has_load_at && o->load < 0)
    return cli_usage_error("frf", "--load-at places a load: it needs --input fx..mz");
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
  free(d->peak);
}

/* The transmitted channels from the relative displacement X (per G or per
 * unit load) and the total T: re[0..5] totals, then 3 per isolator. */
static void force_channels(const frf_ctx *x, const double xr[6], const double xi[6],
                           const double tr[6], const double ti[6], double *re, double *im)
{
  for (int a = 0; a < 6; a++) {
    re[a] = tr[a];
    im[a] = ti[a];
  }
  for (size_t i = 0; i < iso_model_isolator_count(x->m); i++)
    iso_isolator_force(x->m, i, xr, xi, re + 6 + 3 * i, im + 6 + 3 * i);
}

/* The channels of a unit load: CG accelerations -w^2 X (translations in
 * G), the forces. */
static iso_status load_channels(const frf_ctx *x, double f, double *re, double *im)
{
  double W[6], unit[6] = {0, 0, 0, 0, 0, 0}, xr[6], xi[6], tr[6], ti[6];
  unit[x->o->load] = 1;
  iso_load_at_cg(x->m, unit, unit + 3, x->o->has_load_at ? x->o->load_at : NULL, W);
  iso_status st = iso_load_frf(x->m, x->r, x->zeta, W, f, xr, xi, tr, ti);
  if (st)
    return st;
  const double w2 = 4 * 3.14159265358979323846 * 3.14159265358979323846 * f * f,
               g = iso_model_g(x->m);
  for (int k = 0; k < 6; k++) {
    re[k] = -w2 * xr[k] / (k < 3 ? g : 1.0);
    im[k] = -w2 * xi[k] / (k < 3 ? g : 1.0);
  }
  force_channels(x, xr, xi, tr, ti, re + 6 + 3 * x->o->n_at, im + 6 + 3 * x->o->n_at);
  return ISO_OK;
}

/* T of the six CG DOFs and of the points at f, then the forces; OUT
 * re[n_chan], im[n_chan]. */
static iso_status channels_at(const frf_ctx *x, double f, double *re, double *im)
{
  iso_status st;
  if (x->o->load >= 0) {
    st = load_channels(x, f, re, im);
  } else {
    st = x->H ? iso_transmissibility_loss(x->r, x->zeta, x->H, x->o->input, f, re, im)
              : iso_transmissibility(x->r, x->zeta, x->o->input, f, re, im);
    double xr[6], xi[6], tr[6], ti[6], g = iso_model_g(x->m);
    if (st == ISO_OK && x->o->forces &&
        (st = iso_base_frf(x->m, x->r, x->zeta, x->o->input, f, xr, xi, tr, ti)) == ISO_OK) {
      for (int k = 0; k < 6; k++) { /* per G */
        xr[k] *= g, xi[k] *= g, tr[k] *= g, ti[k] *= g;
      }
      force_channels(x, xr, xi, tr, ti, re + 6 + 3 * x->o->n_at, im + 6 + 3 * x->o->n_at);
    }
  }
  if (st)
    return st;
  for (size_t p = 0; p < x->o->n_at; p++) {
    double off[3] = {x->o->at[p][0] - x->cg[0], x->o->at[p][1] - x->cg[1],
                     x->o->at[p][2] - x->cg[2]};
    iso_point_motion(re, off, re + 6 + 3 * p);
    iso_point_motion(im, off, im + 6 + 3 * p);
  }
  return ISO_OK;
}

static double chan_mag(const frf_ctx *x, size_t c, double f)
{
  if (channels_at(x, f, x->re, x->im))
    return NAN;
  return hypot(x->re[c], x->im[c]);
}

/* The maximum of |T_c| in [a, b] by golden-section search, starting from
 * the grid's best value top at ft. */
static void refine_peak(const frf_ctx *x, size_t c, double a, double b, double ft, double top,
                        frf_peak *pk)
{
  const double g = 0.6180339887498949;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = chan_mag(x, c, x1), f2 = chan_mag(x, c, x2);
  for (int it = 0; it < 200 && b - a > 1e-12 * b && isfinite(f1) && isfinite(f2); it++) {
    if (f1 > f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a);
      f1 = chan_mag(x, c, x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a);
      f2 = chan_mag(x, c, x2);
    }
  }
  pk->chan = c;
  pk->f_hz = ft;
  pk->mag = top;
  if (isfinite(f1) && isfinite(f2) && (f1 > top || f2 > top)) {
    pk->f_hz = f1 > f2 ? x1 : x2;
    pk->mag = f1 > f2 ? f1 : f2;
  }
}

/* Peaks: interior local maxima of the sampled magnitude, above 1e-6 of the
 * channel's largest value (smaller ones are rounding noise), each refined
 * between its grid neighbours.  CLI_OK or CLI_FAILED (out of memory). */
static int find_peaks(const frf_ctx *x, frf_data *d)
{
  size_t cap = 0;
  for (size_t c = 0; c < d->n_chan; c++) {
    const double *m = d->mag + c * d->n_freq;
    double top = 0;
    for (size_t i = 0; i < d->n_freq; i++)
      if (m[i] > top)
        top = m[i];
    for (size_t i = 1; i + 1 < d->n_freq; i++) {
      if (!(m[i] > m[i - 1] && m[i] >= m[i + 1] && m[i] > 1e-6 * top))
        continue;
      if (d->n_peak == cap) {
        size_t nc = cap ? 2 * cap : 16;
        frf_peak *np = realloc(d->peak, nc * sizeof *np);
        if (!np) {
          fprintf(stderr, "isolayout frf: error: out of memory\n");
          return CLI_FAILED;
        }
        d->peak = np;
        cap = nc;
      }
      refine_peak(x, c, d->f[i - 1], d->f[i + 1], d->f[i], m[i], &d->peak[d->n_peak++]);
    }
  }
  return CLI_OK;
}

static void chan_name(const frf_opts *o, const iso_model *m, size_t c, char *buf, size_t n);

/* The grid and every channel; CLI_OK, or the exit status after the message
 * (out of memory, or a value that is not finite: never printed as a
 * result). */
static int compute(const frf_opts *o, const frf_ctx *x, frf_data *d)
{
  d->n_freq = o->points;
  d->n_chan = n_channels(o, x->m);
  d->f = malloc(d->n_freq * sizeof *d->f);
  d->mag = malloc(d->n_freq * d->n_chan * sizeof *d->mag);
  d->ph = malloc(d->n_freq * d->n_chan * sizeof *d->ph);
  if (!d->f || !d->mag || !d->ph) {
    fprintf(stderr, "isolayout frf: error: out of memory\n");
    return CLI_FAILED;
  }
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
    double *re = x->re, *im = x->im;
    iso_status st = channels_at(x, f, re, im);
    if (st) {
      fprintf(stderr, "%s:1:1: error: the transmissibility at %g Hz: %s%s\n", o->path, f,
              iso_strerror(st),
              st == ISO_ENONFINITE ? " (an undamped mode at that frequency, or an overflow)"
                                   : "");
      return CLI_FAILED;
    }
    for (size_t c = 0; c < d->n_chan; c++) {
      d->mag[c * d->n_freq + i] = hypot(re[c], im[c]);
      d->ph[c * d->n_freq + i] = atan2(im[c], re[c]) * 180.0 / 3.14159265358979323846;
    }
    for (size_t c = 0; c < d->n_chan; c++)
      if (!isfinite(d->mag[c * d->n_freq + i]) || !isfinite(d->ph[c * d->n_freq + i])) {
        char name[96];
        chan_name(o, x->m, c, name, sizeof name);
        fprintf(stderr,
                "%s:1:1: error: |T| of %s at %g Hz is not finite: it overflows double "
                "precision%s\n",
                o->path, name, f, c >= 6 ? " (is the --at point that far from the CG?)" : "");
        return CLI_FAILED;
      }
  }
  return find_peaks(x, d);
}

static void chan_name(const frf_opts *o, const iso_model *m, size_t c, char *buf, size_t n)
{
  static const char *const total[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  size_t t0 = 6 + 3 * o->n_at;
  if (c < 6) {
    snprintf(buf, n, "%s", iso_dof_name((int)c));
  } else if (c < t0) {
    snprintf(buf, n, "p%zu_%s", (c - 6) / 3 + 1, iso_dof_name((int)((c - 6) % 3)));
  } else if (c < t0 + 6) {
    snprintf(buf, n, "%s", total[c - t0]);
  } else {
    iso_isolator iso;
    iso_model_get_isolator(m, (c - t0 - 6) / 3, &iso);
    snprintf(buf, n, "%.60s_F%c", iso.name ? iso.name : "?", "xyz"[(c - t0 - 6) % 3]);
  }
}

/* The refined peaks, 5 significant digits. */
static void print_peaks(const frf_opts *o, const iso_model *m, const frf_data *d)
{
  printf("\nPeaks (local maxima of |T|, refined by golden-section search)\n");
  printf("%10s %12s %14s\n", "output", "f (Hz)", "|T|");
  for (size_t k = 0; k < d->n_peak; k++) {
    char name[96];
    chan_name(o, m, d->peak[k].chan, name, sizeof name);
    printf("%10s %12.5g %14.5g\n", name, d->peak[k].f_hz, d->peak[k].mag);
  }
}

static void print_text(const frf_opts *o, const iso_model *m, const frf_data *d)
{
  iso_units u = iso_model_units(m);
  const char *fu = iso_units_force(u), *lu = iso_units_length(u);
  if (o->load >= 0) {
    printf("Response to a unit load %s on the body (load input)", load_names[o->load]);
    if (o->has_load_at)
      printf(" at (%g, %g, %g) %s\n", o->load_at[0], o->load_at[1], o->load_at[2], lu);
    else
      printf(" at the CG\n");
    printf("accelerations: translations in G, rotations in rad/s^2, per %s%s%s of load\n", fu,
           o->load >= 3 ? "-" : "", o->load >= 3 ? lu : "");
    printf("transmitted into the structure per unit load: Fx..Mz the total force and moment "
           "about the CG, <isolator>_F the isolators' forces (model frame); for a unit force, "
           "|F| / |F_input| is the force transmissibility\n");
  } else {
    printf("Acceleration transmissibility, base input along %s\n", iso_dof_name(o->input));
    printf("translations in G/G; rotations in rad/s^2 per %s/s^2 of input (rad/%s)\n", lu, lu);
    if (o->forces)
      printf("transmitted into the structure per G of input: Fx..Mz the total force (%s) and "
           "moment (%s-%s) about the CG, <isolator>_F the isolators' forces (model frame, %s)\n",
           fu, fu, lu, fu);
  }
  for (size_t p = 0; p < o->n_at; p++)
    printf("p%zu = (%g, %g, %g) %s\n", p + 1, o->at[p][0], o->at[p][1], o->at[p][2],
           iso_units_length(u));
  printf("%12s", "f (Hz)");
  for (size_t c = 0; c < d->n_chan; c++) {
    char name[96];
    chan_name(o, m, c, name, sizeof name);
    printf(" %12s", name);
  }
  printf("\n");
  for (size_t i = 0; i < d->n_freq; i++) {
    printf("%12.5g", d->f[i]);
    for (size_t c = 0; c < d->n_chan; c++)
      printf(" %12.5g", d->mag[c * d->n_freq + i]);
    printf("\n");
  }
  print_peaks(o, m, d);
}

static void print_csv(const frf_opts *o, const iso_model *m, const frf_data *d)
{
  printf("frequency_hz");
  for (size_t c = 0; c < d->n_chan; c++) {
    char name[96];
    chan_name(o, m, c, name, sizeof name);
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

/* JSON: the transmitted channels (total, then each isolator's). */
static void print_json_forces(const frf_opts *o, const iso_model *m, const frf_data *d)
{
  const char *blocks[2] = {"transmissibility", "phase_deg"};
  printf(", \"transmitted\": {");
  static const char *const total[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  size_t t0 = 6 + 3 * o->n_at, n_iso = iso_model_isolator_count(m);
  for (int b = 0; b < 2; b++) {
    const double *src = b ? d->ph : d->mag;
    printf("%s\"%s\": {", b ? ", " : "", blocks[b]);
    for (size_t c = 0; c < 6; c++) {
      printf("%s\"%s\": ", c ? ", " : "", total[c]);
      cli_json_array(stdout, src + (t0 + c) * d->n_freq, d->n_freq);
    }
    printf("}");
  }
  printf("}, \"isolators\": [");
  for (size_t i = 0; i < n_iso; i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    printf("%s{\"name\": ", i ? ", " : "");
    cli_json_string(stdout, iso.name);
    for (int b = 0; b < 2; b++) {
      const double *src = b ? d->ph : d->mag;
      printf(", \"%s\": {", b ? "phase_deg" : "force");
      for (size_t k = 0; k < 3; k++) {
        printf("%s\"%s\": ", k ? ", " : "", iso_dof_name((int)k));
        cli_json_array(stdout, src + (t0 + 6 + 3 * i + k) * d->n_freq, d->n_freq);
      }
      printf("}");
    }
    printf("}");
  }
  printf("]");
}

static void print_json(const frf_opts *o, const iso_model *m, const frf_data *d,
                       const iso_sanity *san)
{
  printf("{\"input\": \"%s\", \"input_kind\": \"%s\", ",
         o->load >= 0 ? load_names[o->load] : iso_dof_name(o->input),
         o->load >= 0 ? "load" : "base");
  if (o->load >= 0 && o->has_load_at) {
    printf("\"load_at\": ");
    cli_json_array(stdout, o->load_at, 3);
    printf(", ");
  }
  printf("\"units\": ");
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
  printf("]");
  if (o->forces)
    print_json_forces(o, m, d);
  printf(", \"peaks\": [");

  for (size_t k = 0; k < d->n_peak; k++) {
    char name[96];
    chan_name(o, m, d->peak[k].chan, name, sizeof name);
    printf("%s{\"output\": ", k ? ", " : "");
    cli_json_string(stdout, name);
    printf(", \"frequency_hz\": %.17g, \"transmissibility\": %.17g}", d->peak[k].f_hz,
           d->peak[k].mag);
  }
  printf("]");
  cli_json_warnings(stdout, san);
  printf("}\n");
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
  frf_data d = {0, 0, NULL, NULL, NULL, 0, NULL};
  double H[6][6];
  iso_modal_work *w = NULL;
  iso_modes r;
  double *re_buf = NULL, *im_buf = NULL;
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
  frf_ctx x = {&o, m, &r, zeta, NULL, {0, 0, 0}, NULL, NULL};
  iso_model_get_cg(m, x.cg);
  x.re = re_buf = malloc(n_channels(&o, m) * sizeof *re_buf);
  x.im = im_buf = malloc(n_channels(&o, m) * sizeof *im_buf);
  if (!re_buf || !im_buf) {
    fprintf(stderr, "isolayout frf: error: out of memory\n");
    rc = CLI_FAILED;
    goto done;
  }
  if (iso_modes_loss_matrix(m, &r, H))
    x.H = (const double(*)[6])H;
  if ((rc = compute(&o, &x, &d)) != CLI_OK)
    goto done;
  iso_sanity san; /* with results only: an error stays one line */
  cli_warn_sanity(o.path, m, &r, &san);
  if (o.csv)
    print_csv(&o, m, &d);
  else if (o.json)
    print_json(&o, m, &d, &san);
  else
    print_text(&o, m, &d);
done:
  free(re_buf);
  free(im_buf);
  data_free(&d);
  iso_modal_work_free(w);
  iso_problem_free(p);
  return rc;
}
