/*
 * cmd_optimize.c - `isolayout optimize`: search the design section's
 * variables, then write the best layout and its report:
 *   DIR/best.yaml      complete problem file at the best point
 *   DIR/report.md      summary, variables, goals, modes, convergence, pictures
 *   DIR/history.csv    evaluation, objective, best so far
 *   DIR/summary.json   the --json summary
 *   DIR/layout.svg, convergence.svg, transmissibility_{x,y,z}.svg,
 *   DIR/env_<stem>.svg (one per environment; stem: a safe file name)
 * DIR is taken (locked, checked to hold only isolayout's files) before the
 * search, through isolayout/outdir.h: every file is written under a fresh
 * temporary name and renamed when complete; files of the previous run that
 * this one does not write are removed.  Ctrl-C or SIGTERM stops the
 * search; the best layout found so far is still written.
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "isolayout/report.h"

typedef struct opt_args {
  const char *path, *out, *algorithm;
  size_t max_evals;
  int has_max_evals, has_seed, has_max_seconds, json, force, restart;
  unsigned long seed;
  double max_seconds;
} opt_args;

static int parse_args(int argc, char **argv, opt_args *a)
{
  memset(a, 0, sizeof *a);
  for (int i = 1; i < argc; i++) {
    const char *s = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    size_t sz;
    double dv;
    if (!strcmp(s, "--json")) {
      a->json = 1;
      continue;
    }
    if (!strcmp(s, "--force") || !strcmp(s, "--restart")) {
      *(!strcmp(s, "--force") ? &a->force : &a->restart) = 1;
      continue;
    }
    if (!strcmp(s, "--out") || !strcmp(s, "--algorithm") || !strcmp(s, "--max-evaluations") ||
        !strcmp(s, "--seed") || !strcmp(s, "--max-seconds")) {
      if (!v)
        return cli_usage_error("optimize", "%s needs a value", s);
      i++;
      if (!strcmp(s, "--out")) {
        a->out = v;
      } else if (!strcmp(s, "--algorithm")) {
        a->algorithm = v;
      } else if (!strcmp(s, "--max-evaluations")) {
        if (cli_parse_size(v, &sz) || sz == 0)
          return cli_usage_error("optimize", "--max-evaluations needs a positive integer");
        a->max_evals = sz;
        a->has_max_evals = 1;
      } else if (!strcmp(s, "--seed")) {
        if (cli_parse_size(v, &sz) || sz > 4294967295u)
          return cli_usage_error("optimize", "--seed needs an integer in [0, 2^32)");
        a->seed = (unsigned long)sz;
        a->has_seed = 1;
      } else {
        if (cli_parse_double(v, &dv) || dv < 0)
          return cli_usage_error("optimize", "--max-seconds needs a number >= 0");
        a->max_seconds = dv;
        a->has_max_seconds = 1;
      }
      continue;
    }
    if (s[0] == '-' && s[1])
      return cli_usage_error("optimize", "unknown option '%s'", s);
    if (a->path)
      return cli_usage_error("optimize", "more than one FILE");
    a->path = s;
  }
  if (!a->path)
    return cli_usage_error("optimize", "missing FILE");
  return CLI_OK;
}

/* DIR defaults to the problem file's stem + ".out" in the working directory. */
static void default_out(const char *path, char *buf, size_t n)
{
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  const char *dot = strrchr(base, '.');
  size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
  snprintf(buf, n, "%.*s.out", (int)len, base);
}

static void show_progress(const iso_progress *p, void *user)
{
  (void)user;
  fprintf(stderr, "\r  %8zu evaluations  best %-12.6g  goals met %zu/%zu  %7.1f s ",
          p->evaluations, p->best_objective, p->goals_met, p->goals, p->elapsed_seconds);
  fflush(stderr);
}

/* ---- files --------------------------------------------------------------- */

/* Every file goes through the run's output directory (isolayout/outdir.h):
 * a fresh temporary name, renamed when complete. */
static FILE *open_out(iso_outdir *od, const char *name, iso_outfile **of)
{
  if (iso_outdir_begin(od, name, of) != ISO_OK) {
    fprintf(stderr, "isolayout optimize: error: %s\n", iso_outdir_message(od));
    return NULL;
  }
  return iso_outfile_stream(*of);
}

static int close_out(iso_outdir *od, iso_outfile *of)
{
  if (iso_outfile_end(of, 1) != ISO_OK) {
    fprintf(stderr, "isolayout optimize: error: %s\n", iso_outdir_message(od));
    return -1;
  }
  return 0;
}

/* A picture's path in the directory (recorded as this run's). */
static int picture_path(iso_outdir *od, const char *name, char *buf, size_t n)
{
  if (iso_outdir_claim(od, name, buf, n) != ISO_OK) {
    fprintf(stderr, "isolayout optimize: warning: could not draw %s: %s\n", name,
            iso_outdir_message(od));
    return -1;
  }
  return 0;
}

static void draw_warning(const char *path)
{
  fprintf(stderr, "isolayout optimize: warning: could not draw %s\n", path);
}

static const char *goal_text(const iso_goal *g, char *buf, size_t n)
{
  switch (g->kind) {
  case ISO_GOAL_BAND:
    if (g->dof >= 0)
      snprintf(buf, n, "band: mode of DOF %s in [%g, %g] Hz", iso_dof_name(g->dof), g->min_hz,
               g->max_hz);
    else if (g->modes == 0x3f)
      snprintf(buf, n, "band: all modes in [%g, %g] Hz", g->min_hz, g->max_hz);
    else {
      int len = snprintf(buf, n, "band: modes");
      for (int j = 0; j < 6 && len < (int)n; j++)
        if ((g->modes >> j) & 1u)
          len += snprintf(buf + len, n - (size_t)len, " %d", j + 1);
      if (len < (int)n)
        snprintf(buf + len, n - (size_t)len, " in [%g, %g] Hz", g->min_hz, g->max_hz);
    }
    break;
  case ISO_GOAL_TARGET:
    snprintf(buf, n, "target: mode %d at %g Hz +/- %g %%", g->mode + 1, g->hz,
             100 * g->tolerance);
    break;
  case ISO_GOAL_DECOUPLING:
    snprintf(buf, n, "decoupling: KED share >= %g%s", g->min_fraction,
             g->dofs == 0x3f ? " (all modes)" : " (selected DOFs)");
    break;
  case ISO_GOAL_SEPARATION:
    snprintf(buf, n, "separation: consecutive ratio >= %g", g->min_ratio);
    break;
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
  case ISO_GOAL_SWAY:
  case ISO_GOAL_ISOLATOR_LOAD:
  case ISO_GOAL_STATIC_DEFLECTION:
  case ISO_GOAL_TRANSMISSIBILITY: {
    char where[96] = "";
    if (g->has_at)
      snprintf(where, sizeof where, " at (%g, %g, %g)%s%s", g->at[0], g->at[1], g->at[2],
               g->axis >= 0 ? " along " : "", g->axis >= 0 ? iso_dof_name(g->axis) : "");
    else if (g->dof >= 0)
      snprintf(where, sizeof where, " of CG %s", iso_dof_name(g->dof));
    if (g->kind == ISO_GOAL_TRANSMISSIBILITY)
      snprintf(buf, n, "transmissibility%s at %g Hz, input %s, <= %g", where, g->at_hz,
               iso_dof_name(g->input), g->max);
    else
      snprintf(buf, n, "%s%s in %s <= %g", iso_goal_kind_name(g->kind), where, g->environment,
               g->max);
    break;
  }
  case ISO_GOAL_KIND_COUNT:
    buf[0] = 0;
    break;
  }
  return buf;
}

static void write_summary_json(FILE *f, const iso_design *d, const iso_optimize_result *r,
                               const char *best_file)
{
  fprintf(f, "{\"status\": \"%s\", \"objective\": ", iso_opt_outcome_name(r->outcome));
  cli_json_number(f, r->objective);
  fprintf(f, ", \"evaluations\": %zu, \"wall_seconds\": %.3f, \"variables\": {",
          r->evaluations, r->wall_seconds);
  for (size_t i = 0; i < r->n; i++) {
    fprintf(f, "%s", i ? ", " : "");
    cli_json_string(f, iso_design_variable(d, i)->name);
    fprintf(f, ": ");
    cli_json_number(f, r->x[i]);
  }
  fprintf(f, "}, \"frequencies_hz\": ");
  cli_json_array(f, r->best.modes.freq_hz, 6);
  fprintf(f, ", \"goals\": [");
  for (size_t g = 0; g < r->best.n_goals; g++) {
    const iso_goal_result *gr = &r->best.goal[g];
    fprintf(f, "%s{\"kind\": \"%s\", \"hard\": %s, \"satisfied\": %s, \"value\": ", g ? ", " : "",
            iso_goal_kind_name(iso_design_goal(d, g)->kind),
            iso_design_goal(d, g)->hard ? "true" : "false", gr->satisfied ? "true" : "false");
    cli_json_number(f, gr->value);
    fprintf(f, ", \"margin\": ");
    cli_json_number(f, gr->margin);
    fprintf(f, ", \"penalty\": ");
    cli_json_number(f, gr->penalty);
    fprintf(f, "}");
  }
  fprintf(f, "], \"best_file\": ");
  cli_json_string(f, best_file);
  /* how the search ran and ended, and the objective */
  const iso_optimizer_settings *o = &r->settings;
  fprintf(f, ", \"settings\": {\"algorithm\": ");
  cli_json_string(f, o->algorithm);
  fprintf(f, ", \"local_algorithm\": ");
  cli_json_string(f, o->local_algorithm);
  fprintf(f, ", \"max_evaluations\": %zu, \"max_seconds\": ", o->max_evaluations);
  cli_json_number(f, o->max_seconds);
  fprintf(f, ", \"seed\": %lu, \"margin\": ", o->seed);
  cli_json_number(f, o->margin);
  fprintf(f, "}, \"ending\": ");
  cli_json_string(f, r->ending);
  const iso_objective_spec *spec = iso_design_objective(d);
  if (spec->kind != ISO_OBJ_NONE) {
    fprintf(f, ", \"design_objective\": {\"sense\": \"%s\", \"quantity\": ",
            spec->maximize ? "maximize" : "minimize");
    cli_json_string(f, spec->quantity);
    fprintf(f, ", \"best\": ");
    cli_json_number(f, r->objective_value);
    fprintf(f, ", \"first_feasible_evaluation\": %zu, \"at_first_feasible\": ",
            r->first_feasible_evaluation);
    cli_json_number(f, r->first_feasible_value);
    fprintf(f, "}");
  }
  fprintf(f, "}\n");
}

static void md_modes(FILE *f, const iso_modes *md, const int assign[6])
{
  fprintf(f, "| mode | f (Hz) | assigned DOF | KED x | y | z | rx | ry | rz |\n");
  fprintf(f, "|---:|---:|:---:|---:|---:|---:|---:|---:|---:|\n");
  for (int j = 0; j < 6; j++) {
    fprintf(f, "| %d | %.4f | %s |", j + 1, md->freq_hz[j], iso_dof_name(assign[j]));
    for (int k = 0; k < 6; k++)
      fprintf(f, " %.1f%s |", fabs(md->ked[j][k]) < 5e-4 ? 0.0 : 100 * md->ked[j][k],
              k == assign[j] ? " *" : "");
    fprintf(f, "\n");
  }
  fprintf(f, "\nKED in percent of each mode's kinetic energy; * marks the DOF the mode is "
             "assigned to (one-to-one assignment maximizing the total share).\n\n");
  fprintf(f, "Mode shapes (mass-normalized, largest entry positive):\n\n");
  fprintf(f, "| mode | x | y | z | rx | ry | rz |\n|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int j = 0; j < 6; j++) {
    double big = 0;
    for (int k = 0; k < 6; k++)
      big = fabs(md->shape[j][k]) > big ? fabs(md->shape[j][k]) : big;
    fprintf(f, "| %d |", j + 1);
    for (int k = 0; k < 6; k++)
      fprintf(f, " %.4g |", fabs(md->shape[j][k]) <= 1e-12 * big ? 0.0 : md->shape[j][k]);
    fprintf(f, "\n");
  }
  fprintf(f, "\nEffective modal mass (input mass units; rotations mass x length^2):\n\n");
  fprintf(f, "| mode | x | y | z | rx | ry | rz |\n|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int j = 0; j < 6; j++) {
    fprintf(f, "| %d |", j + 1);
    for (int k = 0; k < 6; k++)
      fprintf(f, " %.5g |", md->effective_mass[j][k] < 1e-12 * md->effective_mass_total[k]
                                ? 0.0
                                : md->effective_mass[j][k]);
    fprintf(f, "\n");
  }
  fprintf(f, "| total |");
  for (int k = 0; k < 6; k++)
    fprintf(f, " %.5g |", md->effective_mass_total[k]);
  fprintf(f, "\n\n");
}

static void write_report(FILE *f, const char *path, const iso_model *m, const iso_design *d,
                         const iso_optimize_result *r, int have_damping)
{
  iso_units u = iso_model_units(m);
  fprintf(f, "# isolayout optimize: %s\n\n", iso_model_name(m)[0] ? iso_model_name(m) : path);
  fprintf(f, "Problem `%s`: %zu isolators, mass %g %s, units %s; %zu variables, %zu goals.\n\n",
          path, iso_model_isolator_count(m), iso_model_mass(m), iso_units_mass(u),
          iso_units_name(u), iso_design_variable_count(d), iso_design_goal_count(d));
  fprintf(f, "**Result: %s** - objective %.6g after %zu evaluations (%s).\n\n",
          iso_opt_outcome_name(r->outcome), r->objective, r->evaluations, r->message);
  const iso_objective_spec *spec = iso_design_objective(d);
  if (spec->kind != ISO_OBJ_NONE) {
    fprintf(f, "**Objective: %s %s** - %.6g at the best layout",
            spec->maximize ? "maximize" : "minimize", spec->quantity, r->objective_value);
    if (r->first_feasible_evaluation)
      fprintf(f, "; %.6g at the first layout that met every goal (evaluation %zu)",
              r->first_feasible_value, r->first_feasible_evaluation);
    else
      fprintf(f, "; no evaluated layout met every goal");
    fprintf(f, ".  Among layouts that meet every goal the better objective wins (docs/"
               "optimizer.md).\n\n");
  }
  fprintf(f, "## Variables\n\n| variable | drives | start | best | bounds | on a bound |\n");
  fprintf(f, "|---|---|---:|---:|---|:---:|\n");
  for (size_t i = 0; i < r->n; i++) {
    const iso_variable *v = iso_design_variable(d, i);
    fprintf(f, "| %s | %zu field%s | %.6g | %.6g | [%g, %g] | %s |\n", v->name, v->n_links,
            v->n_links == 1 ? "" : "s", r->x_start[i], r->x[i], v->lo, v->hi,
            (r->x[i] - v->lo <= 1e-9 * (v->hi - v->lo)) ? "lower"
            : (v->hi - r->x[i] <= 1e-9 * (v->hi - v->lo)) ? "upper"
                                                           : "");
  }
  fprintf(f, "\n## Goals\n\n| # | goal | hard | value | margin | penalty | satisfied |\n");
  fprintf(f, "|---:|---|:---:|---:|---:|---:|:---:|\n");
  for (size_t g = 0; g < r->best.n_goals; g++) {
    const iso_goal_result *gr = &r->best.goal[g];
    char buf[160];
    fprintf(f, "| %zu | %s | %s | %.6g | %.4g | %.4g | %s |\n", g + 1,
            goal_text(iso_design_goal(d, g), buf, sizeof buf),
            iso_design_goal(d, g)->hard ? "yes" : "", gr->value, gr->margin, gr->penalty,
            gr->satisfied ? "yes" : "**no**");
  }
  fprintf(f, "\nPenalties: band and target use squared log distances, decoupling the "
             "squared shortfall of the KED share, separation the squared log shortfall of "
             "the ratio (formulas in docs/optimizer.md).\n\n");
  fprintf(f, "## Modes of the best layout\n\n");
  md_modes(f, &r->best.modes, r->best.assignment);
  fprintf(f, "## Convergence\n\n");
  size_t first_sat = 0;
  for (size_t e = 0; e < r->history_length; e++)
    if (r->history_best[e] <= 0) {
      first_sat = e + 1;
      break;
    }
  fprintf(f, "- evaluations: %zu; local polishes (auto): %zu; NLopt's last code: %s\n",
          r->evaluations, r->local_runs, iso_optimize_code_name(r->nlopt_code));
  fprintf(f, "- the search ended: %s\n", r->ending);
  fprintf(f, "- settings: algorithm %s, at most %zu evaluations, seed %lu, margin %g\n",
          r->settings.algorithm, r->settings.max_evaluations, r->settings.seed,
          r->settings.margin);
  fprintf(f, "- objective at the start: %.6g; best: %.6g\n",
          r->history_length ? r->history[0] : NAN, r->objective);
  if (first_sat)
    fprintf(f, "- every goal met first at evaluation %zu\n", first_sat);
  fprintf(f, "- wall time: %.2f s\n\n", r->wall_seconds);
  fprintf(f, "![convergence](convergence.svg)\n\n## Pictures\n\n![layout](layout.svg)\n\n");
  if (have_damping)
    for (int a = 0; a < 3; a++)
      fprintf(f, "![transmissibility, base input along %s](transmissibility_%s.svg)\n\n",
              iso_dof_name(a), iso_dof_name(a));
  else
    fprintf(f, "(No damping section: transmissibility pictures are not drawn.)\n");
}

/* The best layout's response to each environment: a table in report.md
 * and a picture env_<name>.svg per environment. */
static void write_environments(FILE *f, iso_outdir *od, const iso_problem *p,
                               const iso_model *best, const iso_optimize_result *r)
{
  size_t n = iso_problem_environment_count(p);
  if (n == 0 || r->best.status != ISO_OK)
    return;
  /* The pictures' names: env_<stem>.svg, the stem a safe file name made
   * from the environment's name (outdir.h), shown where it differs. */
  char (*stem)[ISO_OUTDIR_NAME_MAX + 1] = calloc(n, sizeof *stem);
  int *drawn = calloc(n, sizeof *drawn);
  if (!stem || !drawn) {
    free(stem);
    free(drawn);
    fprintf(f, "## Environments\n\n(out of memory)\n\n");
    return;
  }
  for (size_t e = 0; e < n; e++)
    if (iso_outdir_stem(od, iso_problem_environment(p, e)->name, stem[e], sizeof stem[e]) !=
        ISO_OK)
      stem[e][0] = '\0';
  double zeta[6] = {0, 0, 0, 0, 0, 0};
  int damped = iso_model_get_damping(best, zeta) == ISO_OK;
  iso_units u = iso_model_units(best);
  fprintf(f, "## Environments\n\n");
  fprintf(f, "Responses of the best layout (`isolayout response best.yaml` prints the full "
             "tables).  CG values: GRMS (psd), peak G (shock), amplitude G (sine) or "
             "deflection in %s (static); sway and load are the largest isolator's, as "
             "fractions of its sway space and rated load (3 sigma for psd).\n\n",
             iso_units_length(u));
  fprintf(f, "| environment | kind | x | y | z | largest sway | largest load | limits |\n");
  fprintf(f, "|---|---|---:|---:|---:|---:|---:|:---:|\n");
  for (size_t e = 0; e < n; e++) {
    const iso_environment *env = iso_problem_environment(p, e);
    iso_env_result res;
    if (env->kind != ISO_ENV_STATIC && !damped) {
      fprintf(f, "| %s | %s | (no damping section) | | | | | |\n", env->name,
              iso_env_kind_name(env->kind));
      continue;
    }
    if (iso_env_analyze(best, &r->best.modes, zeta, env, NULL, 0, &res) != ISO_OK) {
      fprintf(f, "| %s | %s | (no response: unrestrained or undamped) | | | | | |\n",
              env->name, iso_env_kind_name(env->kind));
      continue;
    }
    fprintf(f, "| %s | %s | %.4g | %.4g | %.4g |", env->name, iso_env_kind_name(env->kind),
            res.cg[0], res.cg[1], res.cg[2]);
    double fr[2] = {res.max_sway_fraction, res.max_load_fraction};
    for (int k = 0; k < 2; k++) {
      if (isnan(fr[k]))
        fprintf(f, " - |");
      else
        fprintf(f, " %.1f %% |", 100 * fr[k]);
    }
    fprintf(f, " %s |\n", fr[0] > 1 || fr[1] > 1 ? "**exceeded**" : "ok");
    char name[ISO_OUTDIR_NAME_MAX + 8], pic[ISO_OUTDIR_PATH_MAX + sizeof name + 2];
    snprintf(name, sizeof name, "env_%s.svg", stem[e]);
    if (stem[e][0] && picture_path(od, name, pic, sizeof pic) == 0) {
      if (iso_plot_environment(pic, best, env, &res) == ISO_OK)
        drawn[e] = 1;
      else
        draw_warning(pic);
    }
    iso_env_result_free(&res);
  }
  fprintf(f, "\n");
  for (size_t e = 0; e < n; e++) {
    const char *name = iso_problem_environment(p, e)->name;
    if (!drawn[e])
      continue;
    if (strcmp(name, stem[e]) != 0)
      fprintf(f, "Environment `%s` is drawn in `env_%s.svg` (its name made a safe file "
                 "name).\n\n",
              name, stem[e]);
    fprintf(f, "![%s](env_%s.svg)\n\n", name, stem[e]);
  }
  free(stem);
  free(drawn);
}

static int write_outputs(const opt_args *a, iso_outdir *od, const iso_problem *p,
                         const iso_design *d, const iso_optimize_result *r)
{
  const iso_model *base = iso_problem_model(p);
  iso_model *best = iso_model_clone(base);
  if (!best || iso_design_apply(d, r->x, best) != ISO_OK) {
    iso_model_free(best);
    return -1;
  }
  int rc = -1;
  FILE *f;
  iso_outfile *of = NULL;
  char pic[ISO_OUTDIR_PATH_MAX + ISO_OUTDIR_NAME_MAX + 2];
  char best_path[ISO_OUTDIR_PATH_MAX + 16];
  snprintf(best_path, sizeof best_path, "%s/best.yaml", iso_outdir_path(od));
  /* best.yaml, with the settings the search ran with and long time
   * histories beside it (so that it loads) */
  iso_design *used = iso_design_clone(d);
  iso_status wst = used ? iso_design_set_settings(used, &r->settings) : ISO_ENOMEM;
  if (wst == ISO_OK)
    wst = iso_problem_write_file(od, "best.yaml", best, used, r->x, p);
  iso_design_free(used);
  if (wst != ISO_OK) {
    fprintf(stderr, "isolayout optimize: error: %s\n",
            wst == ISO_ERANGE ? "a time history is too long to be written in a form "
                                "isolayout reads back (over 64 MiB as CSV)"
                              : iso_outdir_message(od));
    goto done;
  }
  if (!(f = open_out(od, "history.csv", &of)))
    goto done;
  fprintf(f, "evaluation,objective,best\n");
  for (size_t e = 0; e < r->history_length; e++)
    fprintf(f, "%zu,%.17g,%.17g\n", e + 1, r->history[e], r->history_best[e]);
  if (close_out(od, of))
    goto done;
  if (!(f = open_out(od, "summary.json", &of)))
    goto done;
  write_summary_json(f, d, r, best_path);
  if (close_out(od, of))
    goto done;
  double zeta[6];
  int have_damping = iso_model_get_damping(best, zeta) == ISO_OK;
  if (picture_path(od, "layout.svg", pic, sizeof pic) == 0 &&
      iso_plot_layout(pic, best, d) != ISO_OK)
    draw_warning(pic);
  if (picture_path(od, "convergence.svg", pic, sizeof pic) == 0 &&
      iso_plot_convergence(pic, r->history, r->history_best, r->history_length) != ISO_OK)
    draw_warning(pic);
  if (have_damping && r->best.status == ISO_OK) {
    double fmin = 1e300, fmax = 0;
    for (int j = 0; j < 6; j++)
      if (r->best.modes.freq_hz[j] > 0) {
        fmin = fmin < r->best.modes.freq_hz[j] ? fmin : r->best.modes.freq_hz[j];
        fmax = fmax > r->best.modes.freq_hz[j] ? fmax : r->best.modes.freq_hz[j];
      }
    if (fmax <= 0)
      fmin = fmax = 1;
    for (int ax = 0; ax < 3; ax++) {
      char name[64];
      snprintf(name, sizeof name, "transmissibility_%s.svg", iso_dof_name(ax));
      if (picture_path(od, name, pic, sizeof pic) == 0 &&
          iso_plot_transmissibility(pic, &r->best.modes, zeta, ax, fmin / 10, fmax * 10, d) !=
              ISO_OK)
        draw_warning(pic);
    }
  }
  if (!(f = open_out(od, "report.md", &of)))
    goto done;
  write_report(f, a->path, best, d, r, have_damping);
  write_environments(f, od, p, best, r);
  if (close_out(od, of))
    goto done;
  rc = 0;
done:
  iso_model_free(best);
  return rc;
}

int cmd_optimize(int argc, char **argv)
{
  opt_args a;
  int rc = parse_args(argc, argv, &a);
  if (rc)
    return rc;
  iso_problem *p = NULL;
  int load_rc = cli_load(a.path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  const iso_design *d = iso_problem_design(p);
  if (!d) {
    fprintf(stderr, "%s:1:1: error: optimize needs a 'design' section (variables and goals)\n",
            a.path);
    iso_problem_free(p);
    return CLI_BAD_INPUT;
  }
  iso_optimize_options o = {*iso_design_settings(d), &cli_stop_flag, NULL, NULL, 0.25, 0};
  if (a.algorithm) {
    if (strlen(a.algorithm) >= sizeof o.settings.algorithm ||
        (strcmp(a.algorithm, "auto") && iso_optimize_algorithm_known(a.algorithm) == 0)) {
      iso_problem_free(p);
      return cli_usage_error("optimize", "unknown algorithm '%s'", a.algorithm);
    }
    strcpy(o.settings.algorithm, a.algorithm);
  }
  if (iso_design_objective(d)->kind != ISO_OBJ_NONE && o.settings.algorithm[1] == 'D') {
    iso_problem_free(p);
    return cli_usage_error("optimize", "the design's objective has no gradient for %s: use "
                                       "auto or a derivative-free algorithm (LN_COBYLA, "
                                       "GN_ISRES, ...)",
                           o.settings.algorithm);
  }
  if (a.has_max_evals)
    o.settings.max_evaluations = a.max_evals;
  if (a.has_seed)
    o.settings.seed = a.seed;
  if (a.has_max_seconds)
    o.settings.max_seconds = a.max_seconds;
  /* The output directory is taken before the search: a path that cannot
   * hold the results, or a directory in use or holding other files, is
   * refused now, not after an hour of search. */
  char dir[ISO_OUTDIR_PATH_MAX + 8];
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    default_out(a.path, dir, sizeof dir);
  iso_outdir *od = NULL;
  unsigned flags = ISO_OUTDIR_REPLACE | (a.force ? ISO_OUTDIR_FORCE : 0) |
                   (a.restart ? ISO_OUTDIR_RESTART : 0);
  if ((rc = cli_open_outdir("optimize", dir, flags, &od)) != CLI_OK) {
    iso_problem_free(p);
    return rc;
  }
  int tty = isatty(STDERR_FILENO);
  if (tty)
    o.progress = show_progress;
  /* SIGINT and SIGTERM stop the search; the best layout so far is still
   * written (and the signals stay caught while it is, so no temporary
   * file is left half-written). */
  cli_stop_saved saved;
  cli_catch_stop(&saved);
  iso_optimize_result r;
  iso_status st = iso_optimize(iso_problem_model(p), d, &o, &r);
  if (tty)
    fprintf(stderr, "\n");
  if (st) {
    cli_release_stop(&saved);
    fprintf(stderr, "isolayout optimize: error: %s\n", iso_strerror(st));
    iso_outdir_close(od, 0, NULL, 0);
    iso_problem_free(p);
    return st == ISO_EINVAL ? CLI_BAD_INPUT : CLI_FAILED;
  }
  int wrote = write_outputs(&a, od, p, d, &r) == 0;
  int closed = cli_close_outdir("optimize", od, wrote);
  cli_release_stop(&saved);
  if (!wrote || closed != CLI_OK) {
    rc = CLI_FAILED;
    goto done;
  }
  if (a.json) {
    char best_path[sizeof dir + 16];
    snprintf(best_path, sizeof best_path, "%s/best.yaml", dir);
    write_summary_json(stdout, d, &r, best_path);
  } else {
    printf("%s: %s\n", a.path, r.message);
    printf("objective %.6g; goals met %zu of %zu%s\n", r.objective, r.best.n_satisfied,
           r.best.n_goals, r.interrupted ? " (interrupted: best so far written)" : "");
    printf("frequencies (Hz):");
    for (int j = 0; j < 6; j++)
      printf(" %.3f", r.best.modes.freq_hz[j]);
    printf("\nvariables:");
    for (size_t i = 0; i < r.n; i++)
      printf(" %s=%.6g", iso_design_variable(d, i)->name, r.x[i]);
    printf("\nwrote %s/best.yaml, report.md, history.csv, summary.json and pictures\n", dir);
  }
  rc = r.outcome == ISO_OPT_SATISFIED ? CLI_OK
       : r.outcome == ISO_OPT_UNSATISFIED ? CLI_UNMET
                                          : CLI_FAILED;
done:
  iso_optimize_result_free(&r);
  iso_problem_free(p);
  return rc;
}
