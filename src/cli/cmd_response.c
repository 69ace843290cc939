/*
 * cmd_response.c - `isolayout response`: the layout's responses to the
 * environments of its problem file (random vibration, shock, sine, static)
 * with the isolator limit checks.
 *
 *   isolayout response FILE [--environment NAME] [--at X,Y,Z ...] [--json] [--out DIR]
 *
 * --out DIR writes DIR/response.json, report.md and report.html
 * (iso_response_report_write, isolayout/report.h), a CSV per environment
 * (<stem>.csv: the curve of the CG responses) and a picture per
 * environment (<stem>.svg), where stem is a safe file name made from the
 * environment's name (response.json's "files" gives each), through
 * isolayout/outdir.h: DIR locked and checked to hold only isolayout's
 * files (--force, --restart), each file under a fresh temporary name
 * renamed when done, the previous run's other files removed.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "isolayout/report.h"

#define MAX_AT 16

typedef struct resp_args {
  const char *path, *env_name, *out;
  int json, force, restart;
  size_t n_at;
  double at[MAX_AT][3];
} resp_args;

static int parse_args(int argc, char **argv, resp_args *a)
{
  memset(a, 0, sizeof *a);
  for (int i = 1; i < argc; i++) {
    const char *s = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(s, "--json")) {
      a->json = 1;
    } else if (!strcmp(s, "--force")) {
      a->force = 1;
    } else if (!strcmp(s, "--restart")) {
      a->restart = 1;
    } else if (!strcmp(s, "--environment") || !strcmp(s, "--out") || !strcmp(s, "--at")) {
      if (!v)
        return cli_usage_error("response", "%s needs a value", s);
      i++;
      if (!strcmp(s, "--environment"))
        a->env_name = v;
      else if (!strcmp(s, "--out"))
        a->out = v;
      else if (a->n_at == MAX_AT)
        return cli_usage_error("response", "at most %d --at points", MAX_AT);
      else if (cli_parse_point(v, a->at[a->n_at++]))
        return cli_usage_error("response", "--at must be X,Y,Z, got '%s'", v);
    } else if (s[0] == '-' && s[1]) {
      return cli_usage_error("response", "unknown option '%s'", s);
    } else if (a->path) {
      return cli_usage_error("response", "more than one FILE");
    } else {
      a->path = s;
    }
  }
  if (!a->path)
    return cli_usage_error("response", "missing FILE");
  return CLI_OK;
}

static const char *value_unit(iso_env_kind k, int rotation, iso_units u, char *buf, size_t n)
{
  const char *len = iso_units_length(u);
  switch (k) {
  case ISO_ENV_PSD:
    snprintf(buf, n, "%s", rotation ? "rad/s^2 RMS" : "GRMS");
    break;
  case ISO_ENV_HALF_SINE:
  case ISO_ENV_TIME_HISTORY:
    snprintf(buf, n, "%s", rotation ? "peak rad/s^2" : "peak G");
    break;
  case ISO_ENV_SINE:
    snprintf(buf, n, "%s", rotation ? "amplitude rad/s^2" : "amplitude G");
    break;
  case ISO_ENV_STATIC:
    snprintf(buf, n, "%s", rotation ? "rad" : len);
    break;
  case ISO_ENV_KIND_COUNT:
    buf[0] = 0;
    break;
  }
  return buf;
}

/* 100 x with one decimal, or in %g form once that would pass the column
 * (a fraction of 1e6 is not 100000000.0, nor 1e307 an "inf"). */
static const char *percent(double x, char *buf, size_t n)
{
  double p = 100 * x;
  if (!isfinite(x))
    snprintf(buf, n, "?"); /* the library never reports one (environment.h) */
  else if (fabs(p) < 99999.95)
    snprintf(buf, n, "%.1f", p);
  else if (isfinite(p))
    snprintf(buf, n, "%.3g", p);
  else /* 100 x overflows: the mantissa of x, its exponent + 2 */
    snprintf(buf, n, "%.2fe+%d", x / pow(10.0, floor(log10(fabs(x)))),
             (int)floor(log10(fabs(x))) + 2);
  return buf;
}

/* An analysis that failed: FILE:LINE:1 at the environment, its message
 * (what overflowed, why there is no equilibrium, ...).  Returns the exit
 * status: 3 for a numerical failure or no memory, 2 when the environment
 * cannot be analysed on this layout. */
static int env_error(const char *path, const iso_problem *p, size_t e, iso_status st)
{
  const char *why = iso_model_errmsg(iso_problem_model(p));
  int line;
  iso_problem_environment_position(p, e, &line, NULL);
  fprintf(stderr, "%s:%d:1: error: environment '%s': %s\n", path, line,
          iso_problem_environment(p, e)->name, why[0] ? why : iso_strerror(st));
  return st == ISO_ENOMEM || st == ISO_ENONFINITE ? CLI_FAILED : CLI_BAD_INPUT;
}

static const char *defl_kind(iso_env_kind k)
{
  return k == ISO_ENV_PSD ? "RMS" : k == ISO_ENV_STATIC ? "static" : "peak";
}

/* The forces into the structure: each isolator's (model frame, with the
 * hysteretic part) and the total force and moment about the CG. */
static void print_transmitted(const iso_model *m, const iso_environment *e,
                              const iso_env_result *r)
{
  iso_units u = iso_model_units(m);
  printf("  transmitted into the structure (%s, model frame, %s; moment %s-%s about the CG):\n",
         defl_kind(e->kind), iso_units_force(u), iso_units_force(u), iso_units_length(u));
  printf("  %-10s %11s %11s %11s\n", "name", "Fx", "Fy", "Fz");
  for (size_t i = 0; i < r->n_iso; i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    printf("  %-10.10s %11.4g %11.4g %11.4g\n", iso.name, r->iso[i].transmitted_model[0],
           r->iso[i].transmitted_model[1], r->iso[i].transmitted_model[2]);
  }
  printf("  %-10s %11.4g %11.4g %11.4g   M %11.4g %11.4g %11.4g\n", "total", r->transmitted[0],
         r->transmitted[1], r->transmitted[2], r->transmitted[3], r->transmitted[4],
         r->transmitted[5]);
  printf("  largest isolator force %.5g %s (local axis), total force %.5g %s\n",
         r->max_mount_force, iso_units_force(u), r->transmitted_force, iso_units_force(u));
}

static void print_text(const iso_model *m, const iso_environment *e, const resp_args *a,
                       const iso_env_result *r)
{
  iso_units u = iso_model_units(m);
  char b1[32], b2[32], p1[32], p2[32];
  printf("Environment %s (%s", e->name, iso_env_kind_name(e->kind));
  if (e->axis >= 0 && e->input == ISO_INPUT_BASE)
    printf(", base input along %s", iso_dof_name(e->axis));
  if (e->has_load) {
    printf(", load input: force [%g, %g, %g] %s, moment [%g, %g, %g] %s-%s", e->force[0],
           e->force[1], e->force[2], iso_units_force(u), e->moment[0], e->moment[1],
           e->moment[2], iso_units_force(u), iso_units_length(u));
    if (e->has_at)
      printf(" at (%g, %g, %g)", e->at[0], e->at[1], e->at[2]);
    else
      printf(" at the CG");
    if (e->kind == ISO_ENV_PSD)
      printf(", per unit of the PSD");
  }
  printf(")\n");
  printf("  CG: translations %s, rotations %s\n", value_unit(e->kind, 0, u, b1, sizeof b1),
         value_unit(e->kind, 1, u, b2, sizeof b2));
  printf("   ");
  for (int k = 0; k < 6; k++)
    printf(" %12s", iso_dof_name(k));
  printf("\n   ");
  for (int k = 0; k < 6; k++)
    printf(" %12.5g", r->cg[k]);
  printf("\n");
  for (size_t p = 0; p < a->n_at; p++)
    printf("  point (%g, %g, %g): %12.5g %12.5g %12.5g %s\n", a->at[p][0], a->at[p][1],
           a->at[p][2], r->point[p][0], r->point[p][1], r->point[p][2], b1);
  printf("  isolators (%s deflection along local axes, %s; force %s; sway and load%s):\n",
         defl_kind(e->kind), iso_units_length(u), iso_units_force(u),
         e->kind == ISO_ENV_PSD ? " at 3 sigma" : "");
  printf("  %-10s %11s %11s %11s %11s %11s %11s %8s %8s\n", "name", "dx", "dy", "dz", "fx", "fy",
         "fz", "sway", "load");
  for (size_t i = 0; i < r->n_iso; i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    const iso_env_isolator *q = &r->iso[i];
    printf("  %-10.10s", iso.name);
    for (int l = 0; l < 3; l++)
      printf(" %11.4g", q->deflection[l]);
    for (int l = 0; l < 3; l++)
      printf(" %11.4g", q->force[l]);
    if (isnan(q->sway_fraction))
      printf(" %8s", "-");
    else
      printf(" %7s%%", percent(q->sway_fraction, p1, sizeof p1));
    if (isnan(q->load_fraction))
      printf(" %8s", "-");
    else
      printf(" %7s%%", percent(q->load_fraction, p1, sizeof p1));
    if (q->sway_fraction > 1 || q->load_fraction > 1)
      printf("  OVER LIMIT");
    printf("\n");
  }
  print_transmitted(m, e, r);
  if (!isnan(r->max_sway_fraction) || !isnan(r->max_load_fraction)) {
    printf("  limits: ");
    if (!isnan(r->max_sway_fraction))
      printf("sway %s (largest %s %% of the sway space, margin %s %%)  ",
             r->max_sway_fraction <= 1 ? "ok" : "EXCEEDED",
             percent(r->max_sway_fraction, p1, sizeof p1),
             percent(1 - r->max_sway_fraction, p2, sizeof p2));
    if (!isnan(r->max_load_fraction))
      printf("load %s (largest %s %% of the rated load, margin %s %%)",
             r->max_load_fraction <= 1 ? "ok" : "EXCEEDED",
             percent(r->max_load_fraction, p1, sizeof p1),
             percent(1 - r->max_load_fraction, p2, sizeof p2));
    printf("\n");
  }
  printf("\n");
}

static void json_env(FILE *f, const iso_model *m, const iso_environment *e, const resp_args *a,
                     const iso_env_result *r)
{
  fprintf(f, "{\"name\": ");
  cli_json_string(f, e->name);
  fprintf(f, ", \"kind\": \"%s\", \"input\": \"%s\", \"cg\": {", iso_env_kind_name(e->kind),
          r->input == ISO_INPUT_LOAD ? "load" : "base");
  for (int k = 0; k < 6; k++) {
    fprintf(f, "%s\"%s\": ", k ? ", " : "", iso_dof_name(k));
    cli_json_number(f, r->cg[k]);
  }
  fprintf(f, "}, \"points\": [");
  for (size_t p = 0; p < a->n_at; p++) {
    fprintf(f, "%s{\"at\": ", p ? ", " : "");
    cli_json_array(f, a->at[p], 3);
    fprintf(f, ", \"value\": ");
    cli_json_array(f, r->point[p], 3);
    fprintf(f, "}");
  }
  fprintf(f, "], \"isolators\": [");
  for (size_t i = 0; i < r->n_iso; i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    fprintf(f, "%s{\"name\": ", i ? ", " : "");
    cli_json_string(f, iso.name);
    fprintf(f, ", \"deflection\": ");
    cli_json_array(f, r->iso[i].deflection, 3);
    fprintf(f, ", \"force\": ");
    cli_json_array(f, r->iso[i].force, 3);
    fprintf(f, ", \"sway_fraction\": ");
    cli_json_number(f, r->iso[i].sway_fraction);
    fprintf(f, ", \"load_fraction\": ");
    cli_json_number(f, r->iso[i].load_fraction);
    fprintf(f, ", \"transmitted\": ");
    cli_json_array(f, r->iso[i].transmitted, 3);
    fprintf(f, ", \"transmitted_model\": ");
    cli_json_array(f, r->iso[i].transmitted_model, 3);
    fprintf(f, "}");
  }
  fprintf(f, "], \"max_sway_fraction\": ");
  cli_json_number(f, r->max_sway_fraction);
  fprintf(f, ", \"max_load_fraction\": ");
  cli_json_number(f, r->max_load_fraction);
  fprintf(f, ", \"transmitted\": {\"force\": ");
  cli_json_array(f, r->transmitted, 3);
  fprintf(f, ", \"moment\": ");
  cli_json_array(f, r->transmitted + 3, 3);
  fprintf(f, "}, \"max_mount_force\": ");
  cli_json_number(f, r->max_mount_force);
  fprintf(f, ", \"transmitted_force\": ");
  cli_json_number(f, r->transmitted_force);
  fprintf(f, "}");
}

/* Writes DIR/<stem>.csv with the environment's curve. */
static int write_curve_csv(iso_outdir *od, const char *stem, const iso_environment *e,
                           const iso_env_result *r)
{
  if (!r->n_curve)
    return 0;
  char name[ISO_OUTDIR_NAME_MAX + 8];
  snprintf(name, sizeof name, "%s.csv", stem);
  iso_outfile *of;
  if (iso_outdir_begin(od, name, &of) != ISO_OK)
    return -1;
  FILE *f = iso_outfile_stream(of);
  const char *x = e->kind == ISO_ENV_PSD || e->kind == ISO_ENV_SINE ? "frequency_hz" : "time_s";
  const char *in = e->kind == ISO_ENV_PSD    ? "input_g2_per_hz"
                   : e->kind == ISO_ENV_SINE ? "input_amplitude_g"
                                             : "input_g";
  fprintf(f, "%s,%s", x, in);
  for (int k = 0; k < 6; k++)
    fprintf(f, ",%s", iso_dof_name(k));
  fprintf(f, "\n");
  for (size_t i = 0; i < r->n_curve; i++) {
    fprintf(f, "%.10g,%.10g", r->curve_x[i], r->curve_input[i]);
    for (int k = 0; k < 6; k++)
      fprintf(f, ",%.10g", r->curve[k][i]);
    fprintf(f, "\n");
  }
  return iso_outfile_end(of, 1) == ISO_OK ? 0 : -1;
}

/* --out DIR: the curves, the pictures and response.json of the analyzed
 * environments.  CLI_OK, or the exit status with the reason printed. */
static int write_out(const resp_args *a, const iso_problem *p, size_t only,
                     const iso_modes *md, const iso_env_result *res, const iso_sanity *san)
{
  const iso_model *m = iso_problem_model(p);
  size_t n_env = iso_problem_environment_count(p);
  iso_outdir *od = NULL;
  unsigned flags = ISO_OUTDIR_REPLACE | (a->force ? ISO_OUTDIR_FORCE : 0) |
                   (a->restart ? ISO_OUTDIR_RESTART : 0);
  int rc = cli_open_outdir("response", a->out, flags, &od);
  if (rc != CLI_OK)
    return rc;
  char (*stem)[ISO_OUTDIR_NAME_MAX + 1] = calloc(n_env, sizeof *stem);
  int ok = stem != NULL;
  for (size_t e = 0; e < n_env && ok; e++) {
    if (only != (size_t)-1 && e != only)
      continue;
    const iso_environment *env = iso_problem_environment(p, e);
    ok = iso_outdir_stem(od, env->name, stem[e], sizeof stem[e]) == ISO_OK &&
         write_curve_csv(od, stem[e], env, &res[e]) == 0;
    if (!ok)
      break;
    char name[ISO_OUTDIR_NAME_MAX + 8], pic[ISO_OUTDIR_PATH_MAX + sizeof name + 2];
    snprintf(name, sizeof name, "%s.svg", stem[e]);
    if (iso_outdir_claim(od, name, pic, sizeof pic) != ISO_OK ||
        iso_plot_environment(pic, m, env, &res[e]) != ISO_OK)
      fprintf(stderr, "isolayout response: warning: could not draw %s/%s\n", a->out, name);
  }
  iso_outfile *of = NULL;
  if (ok && (ok = iso_outdir_begin(od, "response.json", &of) == ISO_OK) != 0) {
    FILE *f = iso_outfile_stream(of);
    fprintf(f, "{\"environments\": [");
    for (size_t e = 0, k = 0; e < n_env; e++)
      if (only == (size_t)-1 || e == only) {
        fprintf(f, "%s", k++ ? ", " : "");
        json_env(f, m, iso_problem_environment(p, e), a, &res[e]);
      }
    fprintf(f, "]");
    cli_json_warnings(f, san);
    fprintf(f, ", \"files\": {");
    for (size_t e = 0, k = 0; e < n_env; e++)
      if (only == (size_t)-1 || e == only) {
        fprintf(f, "%s", k++ ? ", " : "");
        cli_json_string(f, iso_problem_environment(p, e)->name);
        fprintf(f, ": ");
        cli_json_string(f, stem[e]);
      }
    fprintf(f, "}}\n");
    ok = iso_outfile_end(of, 1) == ISO_OK;
  }
  if (ok) {
    iso_response_report in = {a->path, p, md, res, only};
    ok = iso_response_report_write(od, &in) == ISO_OK;
  }
  if (!ok)
    fprintf(stderr, "isolayout response: error: %s\n",
            stem ? iso_outdir_message(od) : "out of memory");
  free(stem);
  rc = cli_close_outdir("response", od, ok);
  return ok ? rc : CLI_FAILED;
}

/* Which environments to analyze (every one, or only the one --environment
 * names: *only) and the modal damping they need (zero when only static
 * ones are analyzed and the file has none).  CLI_OK or CLI_BAD_INPUT, the
 * reason printed. */
static int pick_environments(const resp_args *a, const iso_problem *p, size_t *only,
                             double zeta[6])
{
  size_t n_env = iso_problem_environment_count(p);
  *only = (size_t)-1;
  if (n_env == 0) {
    fprintf(stderr, "%s:1:1: error: response needs an 'environments' section\n", a->path);
    return CLI_BAD_INPUT;
  }
  if (a->env_name && iso_problem_find_environment(p, a->env_name, only) != ISO_OK) {
    fprintf(stderr, "isolayout response: error: %s has no environment named '%s'\n", a->path,
            a->env_name);
    return CLI_BAD_INPUT;
  }
  int needs_damping = 0;
  for (size_t e = 0; e < n_env; e++)
    if ((*only == (size_t)-1 || e == *only) &&
        iso_problem_environment(p, e)->kind != ISO_ENV_STATIC)
      needs_damping = 1;
  if (iso_model_get_damping(iso_problem_model(p), zeta) != ISO_OK) {
    if (needs_damping) {
      fprintf(stderr, "%s:1:1: error: response needs a 'damping' section for dynamic environments\n",
              a->path);
      return CLI_BAD_INPUT;
    }
    memset(zeta, 0, 6 * sizeof *zeta);
  }
  return CLI_OK;
}

/* The modal solve, then each picked environment's analysis into res[e].
 * CLI_OK, or the exit status with the reason printed. */
static int analyze(const resp_args *a, const iso_problem *p, size_t only, const double zeta[6],
                   iso_modal_work *w, iso_modes *md, iso_env_result *res)
{
  const iso_model *m = iso_problem_model(p);
  iso_status st = iso_modal_solve(w, m, md);
  if (st) {
    fprintf(stderr, "%s:1:1: error: modal solution failed: %s\n", a->path, iso_strerror(st));
    return CLI_FAILED;
  }
  cli_warn_rigid(a->path, md);
  for (size_t e = 0; e < iso_problem_environment_count(p); e++) {
    if (only != (size_t)-1 && e != only)
      continue;
    const iso_environment *env = iso_problem_environment(p, e);
    st = iso_env_analyze(m, md, zeta, env, (const double(*)[3])a->at, a->n_at, &res[e]);
    if (st)
      return env_error(a->path, p, e, st);
  }
  return CLI_OK;
}

/* The results on stdout: JSON or text. */
static void print_results(const resp_args *a, const iso_problem *p, size_t only,
                          const iso_env_result *res, const iso_sanity *san)
{
  const iso_model *m = iso_problem_model(p);
  size_t n_env = iso_problem_environment_count(p);
  if (a->json) {
    printf("{\"environments\": [");
    for (size_t e = 0, k = 0; e < n_env; e++)
      if (only == (size_t)-1 || e == only) {
        printf("%s", k++ ? ", " : "");
        json_env(stdout, m, iso_problem_environment(p, e), a, &res[e]);
      }
    printf("]");
    cli_json_warnings(stdout, san);
    printf("}\n");
  } else {
    for (size_t e = 0; e < n_env; e++)
      if (only == (size_t)-1 || e == only)
        print_text(m, iso_problem_environment(p, e), a, &res[e]);
  }
}

/* Parse, load, pick, analyze, write --out, print; exceeded limits are a
 * result the engineer must see in the status too (CLI_UNMET). */
int cmd_response(int argc, char **argv)
{
  resp_args a;
  int rc = parse_args(argc, argv, &a);
  if (rc)
    return rc;
  iso_problem *p = NULL;
  int load_rc = cli_load(a.path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  const iso_model *m = iso_problem_model(p);
  size_t n_env = iso_problem_environment_count(p), only;
  iso_modal_work *w = NULL;
  iso_env_result *res = NULL;
  double zeta[6];
  iso_modes md;
  if ((rc = pick_environments(&a, p, &only, zeta)) != CLI_OK)
    goto done;
  rc = CLI_FAILED;
  w = iso_modal_work_new();
  res = calloc(n_env, sizeof *res);
  if (!w || !res || (rc = analyze(&a, p, only, zeta, w, &md, res)) != CLI_OK)
    goto done;
  /* Warnings with results only: an error stays the one line on stderr. */
  iso_sanity san;
  cli_warn_sanity(a.path, m, &md, &san);
  if (a.out) {
    /* Ctrl-C or SIGTERM while the files are written: they are finished
     * (no temporary file left), then the command ends as interrupted. */
    cli_stop_saved saved;
    cli_catch_stop(&saved);
    rc = write_out(&a, p, only, &md, res, &san);
    cli_release_stop(&saved);
    if (rc == CLI_OK && cli_stop_flag)
      rc = CLI_INTERRUPTED;
    if (rc != CLI_OK)
      goto done;
  }
  print_results(&a, p, only, res, &san);
  rc = CLI_OK;
  for (size_t e = 0; e < n_env; e++)
    if (res[e].max_sway_fraction > 1 || res[e].max_load_fraction > 1)
      rc = CLI_UNMET;
done:
  if (res)
    for (size_t e = 0; e < n_env; e++)
      iso_env_result_free(&res[e]);
  free(res);
  iso_modal_work_free(w);
  iso_problem_free(p);
  return rc;
}
