/*
 * optimize_report.c - the files of an optimize run (isolayout/report.h):
 *   DIR/best.yaml      complete problem file at the best point
 *   DIR/history.csv    evaluation, objective, best so far
 *   DIR/summary.json   the --json summary
 *   DIR/layout.svg, convergence.svg, transmissibility_{x,y,z}.svg
 *   DIR/report.md      summary, variables, goals, modes, convergence, pictures,
 *                      and the best layout's response to each environment
 *   DIR/env_<stem>.svg (one per environment; stem: a safe file name)
 *   DIR/report.html    report.md's text as HTML, the 3D view, the modes
 *                      animating and the curves (html_page.c)
 * Every file goes through the run's output directory (isolayout/outdir.h):
 * a fresh temporary name, renamed when complete.  A picture that cannot be
 * drawn is a warning (the numbers are written whatever PLplot does).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/frames.h"
#include "isolayout/optimize.h"
#include "isolayout/problem.h"
#include "isolayout/report.h"
#include "isolayout/response.h"
#include "isolayout/robust.h"
#include "report_int.h"

/* One report run: where it writes and whom it warns. */
typedef struct report_run {
  iso_outdir *od;
  iso_report_warn_fn *warn; /* NULL: warnings are dropped */
  void *warn_user;
} report_run;

static void warnf(report_run *run, const char *fmt, ...) ISO_PRINTF(2, 3);

static void warnf(report_run *run, const char *fmt, ...)
{
  char msg[ISO_OUTDIR_PATH_MAX + 256];
  va_list ap;
  if (!run->warn)
    return;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  run->warn(run->warn_user, msg);
}

/* A picture's path in the directory (recorded as this run's). */
static int picture_path(report_run *run, const char *name, char *buf, size_t n)
{
  if (iso_outdir_claim(run->od, name, buf, n) != ISO_OK) {
    warnf(run, "could not draw %s: %s", name, iso_outdir_message(run->od));
    return -1;
  }
  return 0;
}

static void draw_warning(report_run *run, const char *path)
{
  warnf(run, "could not draw %s", path);
}

/* The robust section's settings and yields: the search's samples and the
 * independent verification (ver). */
static void write_robust_json(FILE *f, const iso_design *d, const iso_optimize_result *r,
                              const iso_robust_result *ver)
{
  const iso_robust_spec *rs = iso_design_robust(d);
  fprintf(f, ", \"robust\": {\"stiffness\": ");
  iso__json_number(f, rs->stiffness);
  fprintf(f, ", \"mass\": ");
  iso__json_number(f, rs->mass);
  fprintf(f, ", \"cg\": ");
  iso__json_number(f, rs->cg);
  fprintf(f, ", \"distribution\": \"%s\", \"min_yield\": ", rs->uniform ? "uniform" : "normal");
  iso__json_number(f, rs->min_yield);
  fprintf(f, ", \"smoothing\": ");
  iso__json_number(f, rs->smoothing);
  fprintf(f, ", \"search\": {\"samples\": %zu, \"seed\": %lu, \"passed\": %zu, \"yield\": ",
          r->robust.samples, rs->seed, r->robust.passed);
  iso__json_number(f, r->robust.yield);
  fprintf(f, ", \"smoothed_yield\": ");
  iso__json_number(f, r->robust.smoothed);
  fprintf(f, "}, \"verified\": {\"samples\": %zu, \"seed\": %llu, \"solver\": \"LAPACK\", "
             "\"passed\": %zu, \"yield\": ",
          ver->samples, (unsigned long long)iso_robust_verify_seed(rs->seed), ver->passed);
  iso__json_number(f, ver->yield);
  fprintf(f, ", \"wilson95_lo\": ");
  iso__json_number(f, ver->lo);
  fprintf(f, ", \"wilson95_hi\": ");
  iso__json_number(f, ver->hi);
  fprintf(f, ", \"unsolved\": %zu}}", ver->unsolved);
}

/* The report's robustness section. */
static void md_robust(FILE *f, const iso_model *m, const iso_design *d,
                      const iso_optimize_result *r, const iso_robust_result *ver)
{
  const iso_robust_spec *rs = iso_design_robust(d);
  fprintf(f, "## Robustness\n\nTolerances: stiffness %g (relative), mass %g (relative), CG %g "
             "%s (absolute), %s (normal: the tolerance is 3 sigma; uniform: the half-width)."
             "\n\n",
          rs->stiffness, rs->mass, rs->cg, iso_units_length(iso_model_units(m)),
          rs->uniform ? "uniform" : "normal");
  fprintf(f, "| sample | draws | seed | solver | passed | yield | Wilson 95 %% |\n"
             "|---|---:|---:|---|---:|---:|---|\n");
  fprintf(f, "| the search's (fixed) | %zu | %lu | modal basis | %zu | %.2f %% (smoothed "
             "%.2f %%) | |\n",
          r->robust.samples, rs->seed, r->robust.passed, 100 * r->robust.yield,
          100 * r->robust.smoothed);
  fprintf(f, "| **independent check** | %zu | %llu | LAPACK | %zu | **%.2f %%** | %.2f %% - "
             "%.2f %% |\n\n",
          ver->samples, (unsigned long long)iso_robust_verify_seed(rs->seed), ver->passed,
          100 * ver->yield, 100 * ver->lo, 100 * ver->hi);
  if (rs->min_yield > 0)
    fprintf(f, "The yield constraint: smoothed yield >= %g on the search's samples (%s).\n\n",
            rs->min_yield, r->robust.smoothed >= rs->min_yield ? "met" : "**not met**");
  fprintf(f, "A sample passes when it meets every goal; the nominal margins are in the goal "
             "table above.  The check draws what `isolayout tolerance best.yaml` draws with "
             "`--seed %llu --samples %zu` (docs/optimizer.md).\n\n",
          (unsigned long long)iso_robust_verify_seed(rs->seed), ver->samples);
}

void iso_optimize_summary_json(FILE *f, const iso_design *d, const iso_optimize_result *r,
                               const char *best_file, const iso_robust_result *ver)
{
  fprintf(f, "{\"status\": \"%s\", \"objective\": ", iso_opt_outcome_name(r->outcome));
  iso__json_number(f, r->objective);
  fprintf(f, ", \"evaluations\": %zu, \"wall_seconds\": %.3f, \"variables\": {",
          r->evaluations, r->wall_seconds);
  for (size_t i = 0; i < r->n; i++) {
    fprintf(f, "%s", i ? ", " : "");
    iso__json_string(f, iso_design_variable(d, i)->name);
    fprintf(f, ": ");
    iso__json_number(f, r->x[i]);
  }
  fprintf(f, "}");
  if (r->n_discrete) {
    fprintf(f, ", \"parts\": {");
    for (size_t k = 0; k < r->n_discrete; k++) {
      const iso_discrete *v = iso_design_discrete(d, k);
      fprintf(f, "%s", k ? ", " : "");
      iso__json_string(f, v->name);
      fprintf(f, ": ");
      iso__json_string(f, iso_design_part(d, v->parts[r->choice[k]])->name);
    }
    fprintf(f, "}, \"parts_search\": {\"combinations\": %zu, \"searched\": %zu, "
               "\"evaluations_per_combination\": %zu, \"relaxed\": %s, "
               "\"relaxed_evaluations\": %zu}",
            r->combinations, r->combinations_searched, r->evaluations_per_combination,
            r->relaxed ? "true" : "false", r->relaxed_evaluations);
  }
  fprintf(f, ", \"frequencies_hz\": ");
  iso__json_array(f, r->best.modes.freq_hz, 6);
  fprintf(f, ", \"goals\": [");
  for (size_t g = 0; g < r->best.n_goals; g++) {
    const iso_goal_result *gr = &r->best.goal[g];
    fprintf(f, "%s{\"kind\": \"%s\", \"hard\": %s, \"satisfied\": %s, \"value\": ", g ? ", " : "",
            iso_goal_kind_name(iso_design_goal(d, g)->kind),
            iso_design_goal(d, g)->hard ? "true" : "false", gr->satisfied ? "true" : "false");
    iso__json_number(f, gr->value);
    fprintf(f, ", \"margin\": ");
    iso__json_number(f, gr->margin);
    fprintf(f, ", \"penalty\": ");
    iso__json_number(f, gr->penalty);
    fprintf(f, "}");
  }
  fprintf(f, "], \"best_file\": ");
  iso__json_string(f, best_file);
  /* how the search ran and ended, and the objective */
  const iso_optimizer_settings *o = &r->settings;
  fprintf(f, ", \"settings\": {\"algorithm\": ");
  iso__json_string(f, o->algorithm);
  fprintf(f, ", \"local_algorithm\": ");
  iso__json_string(f, o->local_algorithm);
  fprintf(f, ", \"max_evaluations\": %zu, \"max_seconds\": ", o->max_evaluations);
  iso__json_number(f, o->max_seconds);
  fprintf(f, ", \"seed\": %lu, \"margin\": ", o->seed);
  iso__json_number(f, o->margin);
  fprintf(f, "}, \"ending\": ");
  iso__json_string(f, r->ending);
  const iso_objective_spec *spec = iso_design_objective(d);
  if (spec->kind != ISO_OBJ_NONE) {
    fprintf(f, ", \"design_objective\": {\"sense\": \"%s\", \"quantity\": ",
            spec->maximize ? "maximize" : "minimize");
    iso__json_string(f, spec->quantity);
    fprintf(f, ", \"best\": ");
    iso__json_number(f, r->objective_value);
    fprintf(f, ", \"first_feasible_evaluation\": %zu, \"at_first_feasible\": ",
            r->first_feasible_evaluation);
    iso__json_number(f, r->first_feasible_value);
    fprintf(f, "}");
  }
  if (ver)
    write_robust_json(f, d, r, ver);
  fprintf(f, "}\n");
}

void iso__report_md_tra(FILE *f, const iso_model *m, const iso_modes *md)
{
  double c[3], t[3], ang, ked[6][6], cg[3], e[3], res;
  iso_frame fr = {ISO_FRAME_TRA, {{0}}, 0, {0, 0, 0}};
  iso_frame_map map;
  int a[6], roll = -1;
  if (iso_model_get_crank_axis(m, c) != ISO_OK || iso_model_tra(m, t, &ang) != ISO_OK ||
      iso_frame_resolve(m, &fr, &map) != ISO_OK)
    return;
  iso_modes_ked_frame(md, &map, ked);
  iso_assign_modes((const double(*)[6])ked, a);
  for (int j = 0; j < 6; j++)
    roll = a[j] == map.roll_dof ? j : roll;
  fprintf(f, "### Torque roll axis\n\n");
  fprintf(f, "Crank axis [%.6f, %.6f, %.6f]; torque roll axis (along J^-1 e_crank) "
             "[%.6f, %.6f, %.6f], %.3f deg from it.  ",
          c[0], c[1], c[2], t[0], t[1], t[2], ang);
  fprintf(f, "Roll mode: mode %d at %.4f Hz, %.2f %% of its kinetic energy in rotation about "
             "the TRA (the tra frame's %s).\n\n",
          roll + 1, md->freq_hz[roll], 100 * ked[roll][map.roll_dof],
          iso_dof_name(map.roll_dof));
  fprintf(f, "KED in the tra frame (origin the CG; its %s axis is the TRA):\n\n",
          iso_dof_name(map.roll_dof - 3));
  fprintf(f, "| mode | f (Hz) | assigned DOF | KED x | y | z | rx | ry | rz |\n");
  fprintf(f, "|---:|---:|:---:|---:|---:|---:|---:|---:|---:|\n");
  for (int j = 0; j < 6; j++) {
    fprintf(f, "| %d | %.4f | %s |", j + 1, md->freq_hz[j], iso_dof_name(a[j]));
    for (int k = 0; k < 6; k++)
      fprintf(f, " %.1f%s |", fabs(ked[j][k]) < 5e-4 ? 0.0 : 100 * ked[j][k],
              k == a[j] ? " *" : "");
    fprintf(f, "\n");
  }
  iso_model_get_cg(m, cg);
  const char *len = iso_units_length(iso_model_units(m));
  if (iso_elastic_centre(md->stiffness, cg, e, &res) != ISO_OK)
    fprintf(f, "\nElastic centre: none (the translational stiffness is singular).\n\n");
  else if (res <= ISO_ELASTIC_CENTRE_TOLERANCE)
    fprintf(f, "\nElastic centre: (%.6g, %.6g, %.6g) %s.\n\n", e[0], e[1], e[2], len);
  else
    fprintf(f, "\nElastic centre: none (no point decouples translation from rotation; the "
               "least-squares point (%.6g, %.6g, %.6g) %s leaves a residual coupling of "
               "%.3g).\n\n",
            e[0], e[1], e[2], len, res);
}

void iso__report_md_modes(FILE *f, const iso_modes *md, const int assign[6])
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

/* The chosen part of each discrete variable (m: the best layout). */
static void md_parts(FILE *f, const iso_model *m, const iso_design *d,
                     const iso_optimize_result *r)
{
  if (!r->n_discrete)
    return;
  fprintf(f, "\n## Parts\n\n| variable | isolators | start | chosen | parts |\n");
  fprintf(f, "|---|---|---|---|---|\n");
  for (size_t k = 0; k < r->n_discrete; k++) {
    const iso_discrete *v = iso_design_discrete(d, k);
    fprintf(f, "| %s | ", v->name);
    for (size_t i = 0; i < v->n_isolators; i++) {
      iso_isolator iso;
      iso_model_get_isolator(m, v->isolators[i], &iso);
      fprintf(f, "%s%s", i ? ", " : "", iso.name);
    }
    fprintf(f, " | %s | **%s** | ", iso_design_part(d, v->parts[v->start])->name,
            iso_design_part(d, v->parts[r->choice[k]])->name);
    for (size_t j = 0; j < v->n_parts; j++)
      fprintf(f, "%s%s", j ? ", " : "", iso_design_part(d, v->parts[j])->name);
    fprintf(f, " |\n");
  }
}

/* How the mixed search shared its budget (docs/optimizer.md "Parts"). */
static void md_parts_search(FILE *f, const iso_optimize_result *r)
{
  if (!r->relaxed)
    fprintf(f, "- parts: all %zu combinations searched (%zu run), each with at most %zu "
               "evaluations (max_evaluations / combinations)\n",
            r->combinations, r->combinations_searched, r->evaluations_per_combination);
  else
    fprintf(f, "- parts: %zu combinations, more than max_combinations %zu: a relaxed search "
               "(%zu evaluations, half the budget), its nearest parts and a neighbourhood "
               "search of %zu combinations, each with at most %zu evaluations\n",
            r->combinations, r->settings.max_combinations, r->relaxed_evaluations,
            r->combinations_searched, r->evaluations_per_combination);
}

/* The variables' table: start, best, bounds and whether the best is on
 * one. */
static void md_variables(FILE *f, const iso_design *d, const iso_optimize_result *r)
{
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
}

/* The convergence list: evaluations, how the search ended, its settings,
 * the objective at the start and the best, the first layout that met
 * every goal, the parts' search and the wall time. */
static void md_convergence(FILE *f, const iso_optimize_result *r)
{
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
  if (r->n_discrete)
    md_parts_search(f, r);
  fprintf(f, "- wall time: %.2f s\n\n", r->wall_seconds);
}

static void write_report(FILE *f, const char *path, const iso_model *m, const iso_design *d,
                         const iso_optimize_result *r, int have_damping,
                         const iso_robust_result *ver)
{
  iso_units u = iso_model_units(m);
  fprintf(f, "# isolayout optimize: %s\n\n", iso_model_name(m)[0] ? iso_model_name(m) : path);
  fprintf(f, "Problem `%s`: %zu isolators, mass %g %s, units %s; %zu variables", path,
          iso_model_isolator_count(m), iso_model_mass(m), iso_units_mass(u), iso_units_name(u),
          iso_design_variable_count(d));
  if (iso_design_discrete_count(d))
    fprintf(f, " and %zu part variables", iso_design_discrete_count(d));
  fprintf(f, ", %zu goals.\n\n", iso_design_goal_count(d));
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
  md_variables(f, d, r);
  md_parts(f, m, d, r);
  fprintf(f, "\n## Goals\n\n| # | goal | hard | value | margin | penalty | satisfied |\n");
  fprintf(f, "|---:|---|:---:|---:|---:|---:|:---:|\n");
  for (size_t g = 0; g < r->best.n_goals; g++) {
    const iso_goal_result *gr = &r->best.goal[g];
    char buf[160];
    fprintf(f, "| %zu | %s | %s | %.6g | %.4g | %.4g | %s |\n", g + 1,
            iso_goal_describe(iso_design_goal(d, g), buf, sizeof buf),
            iso_design_goal(d, g)->hard ? "yes" : "", gr->value, gr->margin, gr->penalty,
            gr->satisfied ? "yes" : "**no**");
  }
  fprintf(f, "\nPenalties: band and target use squared log distances, decoupling the "
             "squared shortfall of the KED share, separation the squared log shortfall of "
             "the ratio (formulas in docs/optimizer.md).\n\n");
  if (ver)
    md_robust(f, m, d, r, ver);
  fprintf(f, "## Modes of the best layout\n\n");
  iso__report_md_modes(f, &r->best.modes, r->best.assignment);
  iso__report_md_tra(f, m, &r->best.modes);
  md_convergence(f, r);
  fprintf(f, "![convergence](convergence.svg)\n\n## Pictures\n\n![layout](layout.svg)\n\n");
  if (have_damping)
    for (int a = 0; a < 3; a++)
      fprintf(f, "![transmissibility, base input along %s](transmissibility_%s.svg)\n\n",
              iso_dof_name(a), iso_dof_name(a));
  else
    fprintf(f, "(No damping section: transmissibility pictures are not drawn.)\n");
}

/* One environment's row of the table: the CG values, the forces, the
 * largest sway and load fractions and whether a limit is exceeded. */
static void md_env_row(FILE *f, const iso_environment *env, const iso_env_result *res)
{
  fprintf(f, "| %s | %s | %.4g | %.4g | %.4g |", env->name, iso_env_kind_name(env->kind),
          res->cg[0], res->cg[1], res->cg[2]);
  fprintf(f, " %.4g | %.4g |", res->max_mount_force, res->transmitted_force);
  double fr[2] = {res->max_sway_fraction, res->max_load_fraction};
  for (int k = 0; k < 2; k++) {
    if (isnan(fr[k]))
      fprintf(f, " - |");
    else
      fprintf(f, " %.1f %% |", 100 * fr[k]);
  }
  fprintf(f, " %s |\n", fr[0] > 1 || fr[1] > 1 ? "**exceeded**" : "ok");
}

/* The best layout's response to each environment: a table in report.md
 * and a picture env_<name>.svg per environment. */
static void write_environments(FILE *f, report_run *run, const iso_problem *p,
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
    if (iso_outdir_stem(run->od, iso_problem_environment(p, e)->name, stem[e], sizeof stem[e]) !=
        ISO_OK)
      stem[e][0] = '\0';
  double zeta[6] = {0, 0, 0, 0, 0, 0};
  int damped = iso_model_get_damping(best, zeta) == ISO_OK;
  iso_units u = iso_model_units(best);
  fprintf(f, "## Environments\n\n");
  fprintf(f, "Responses of the best layout (`isolayout response best.yaml` prints the full "
             "tables).  CG values: GRMS (psd), peak G (shock), amplitude G (sine) or "
             "deflection in %s (static); sway and load are the largest isolator's, as "
             "fractions of its sway space and rated load (3 sigma for psd); mount force is "
             "the largest force an isolator passes into the structure, total the magnitude "
             "of the total force into it, in %s (RMS for psd, docs/environments.md).\n\n",
             iso_units_length(u), iso_units_force(u));
  fprintf(f, "| environment | kind | x | y | z | mount force | total force | largest sway | "
             "largest load | limits |\n");
  fprintf(f, "|---|---|---:|---:|---:|---:|---:|---:|---:|:---:|\n");
  for (size_t e = 0; e < n; e++) {
    const iso_environment *env = iso_problem_environment(p, e);
    iso_env_result res;
    if (env->kind != ISO_ENV_STATIC && !damped) {
      fprintf(f, "| %s | %s | (no damping section) | | | | | | | |\n", env->name,
              iso_env_kind_name(env->kind));
      continue;
    }
    if (iso_env_analyze(best, &r->best.modes, zeta, env, NULL, 0, &res) != ISO_OK) {
      fprintf(f, "| %s | %s | (no response: unrestrained or undamped) | | | | | | | |\n",
              env->name, iso_env_kind_name(env->kind));
      continue;
    }
    md_env_row(f, env, &res);
    char name[ISO_OUTDIR_NAME_MAX + 8], pic[ISO_OUTDIR_PATH_MAX + sizeof name + 2];
    snprintf(name, sizeof name, "env_%s.svg", stem[e]);
    if (stem[e][0] && picture_path(run, name, pic, sizeof pic) == 0) {
      if (iso_plot_environment(pic, best, env, &res) == ISO_OK)
        drawn[e] = 1;
      else
        draw_warning(run, pic);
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

/* The page's environment curves: each environment the best layout
 * responds to (as write_environments() analyzes them), into env[], res[]
 * and ptr[] (pointers into res); returns their count. */
static size_t page_environments(const iso_problem *p, const iso_model *best,
                                const iso_optimize_result *r, const iso_environment **env,
                                iso_env_result *res, const iso_env_result **ptr)
{
  size_t n = iso_problem_environment_count(p), k = 0;
  double zeta[6] = {0, 0, 0, 0, 0, 0};
  int damped = iso_model_get_damping(best, zeta) == ISO_OK;
  if (r->best.status != ISO_OK)
    return 0;
  for (size_t e = 0; e < n; e++) {
    const iso_environment *en = iso_problem_environment(p, e);
    if (en->kind != ISO_ENV_STATIC && !damped)
      continue;
    if (iso_env_analyze(best, &r->best.modes, zeta, en, NULL, 0, &res[k]) != ISO_OK)
      continue;
    env[k] = en;
    ptr[k] = &res[k];
    k++;
  }
  return k;
}

/* report.html: report.md's text (md) and the best layout. */
static iso_status write_page(iso_outdir *od, const iso_optimize_report *in,
                             const iso_model *best, const char *md)
{
  const iso_optimize_result *r = in->result;
  size_t n = iso_problem_environment_count(in->problem), k;
  const iso_environment **env = calloc(n ? n : 1, sizeof *env);
  iso_env_result *res = calloc(n ? n : 1, sizeof *res);
  const iso_env_result **ptr = calloc(n ? n : 1, sizeof *ptr);
  iso_status st = ISO_ENOMEM;
  if (env && res && ptr) {
    k = page_environments(in->problem, best, r, env, res, ptr);
    const char *name = iso_model_name(best);
    char title[256];
    snprintf(title, sizeof title, "isolayout optimize: %s", name[0] ? name : in->problem_path);
    iso__html_page pg = {title, md,  best, in->design, &r->best.modes, r->best.assignment,
                         k,     env, ptr,  NULL, NULL};
    st = iso__html_page_write(od, "report.html", &pg);
    for (size_t e = 0; e < k; e++)
      iso_env_result_free(&res[e]);
  }
  free(env);
  free(res);
  free(ptr);
  return st;
}

/* history.csv: every evaluation's objective and the best so far. */
static iso_status write_history(iso_outdir *od, const iso_optimize_result *r)
{
  iso_outfile *of = NULL;
  iso_status st = iso_outdir_begin(od, "history.csv", &of);
  if (st != ISO_OK)
    return st; /* ISO_EIO, or ISO_ENOMEM */
  FILE *f = iso_outfile_stream(of);
  fprintf(f, "evaluation,objective,best\n");
  for (size_t e = 0; e < r->history_length; e++)
    fprintf(f, "%zu,%.17g,%.17g\n", e + 1, r->history[e], r->history_best[e]);
  return iso_outfile_end(of, 1); /* ISO_EIO, or ISO_ENOMEM */
}

static iso_status write_summary_file(iso_outdir *od, const iso_design *d,
                                     const iso_optimize_result *r, const char *best_path,
                                     const iso_robust_result *ver)
{
  iso_outfile *of = NULL;
  iso_status st = iso_outdir_begin(od, "summary.json", &of);
  if (st != ISO_OK)
    return st; /* ISO_EIO, or ISO_ENOMEM */
  iso_optimize_summary_json(iso_outfile_stream(of), d, r, best_path, ver);
  return iso_outfile_end(of, 1); /* ISO_EIO, or ISO_ENOMEM */
}

/* layout.svg, convergence.svg and (with damping) transmissibility_{x,y,z}.svg. */
static void draw_pictures(report_run *run, const iso_model *best, const iso_design *d,
                          const iso_optimize_result *r, int have_damping, const double zeta[6])
{
  char pic[ISO_OUTDIR_PATH_MAX + ISO_OUTDIR_NAME_MAX + 2];
  if (picture_path(run, "layout.svg", pic, sizeof pic) == 0 &&
      iso_plot_layout(pic, best, d) != ISO_OK)
    draw_warning(run, pic);
  if (picture_path(run, "convergence.svg", pic, sizeof pic) == 0 &&
      iso_plot_convergence(pic, r->history, r->history_best, r->history_length) != ISO_OK)
    draw_warning(run, pic);
  if (!have_damping || r->best.status != ISO_OK)
    return;
  double fmin = 1e300, fmax = 0;
  for (int j = 0; j < 6; j++)
    if (r->best.modes.freq_hz[j] > 0) {
      fmin = fmin < r->best.modes.freq_hz[j] ? fmin : r->best.modes.freq_hz[j];
      fmax = fmax > r->best.modes.freq_hz[j] ? fmax : r->best.modes.freq_hz[j];
    }
  if (fmax <= 0)
    fmin = fmax = 1;
  double H[6][6];
  int has_loss = iso_modes_loss_matrix(best, &r->best.modes, H);
  for (int ax = 0; ax < 3; ax++) {
    char name[64];
    snprintf(name, sizeof name, "transmissibility_%s.svg", iso_dof_name(ax));
    if (picture_path(run, name, pic, sizeof pic) == 0 &&
        iso_plot_transmissibility_loss(pic, &r->best.modes, zeta,
                                       has_loss ? (const double(*)[6])H : NULL, ax, fmin / 10,
                                       fmax * 10, d) != ISO_OK)
      draw_warning(run, pic);
  }
}

iso_status iso_optimize_report_write(iso_outdir *od, const iso_optimize_report *in)
{
  if (!od || !in || !in->problem || !in->design || !in->result)
    return ISO_EINVAL;
  const iso_problem *p = in->problem;
  const iso_design *d = in->design;
  const iso_optimize_result *r = in->result;
  report_run run = {od, in->warn, in->warn_user};
  iso_model *best = iso_model_clone(iso_problem_model(p));
  if (!best)
    return ISO_ENOMEM;
  iso_status st = r->choice ? iso_design_apply_parts(d, r->choice, best) : ISO_OK;
  if (st == ISO_OK)
    st = iso_design_apply(d, r->x, best);
  if (st != ISO_OK)
    goto done;
  char best_path[ISO_OUTDIR_PATH_MAX + 16];
  snprintf(best_path, sizeof best_path, "%s/best.yaml", iso_outdir_path(od));
  /* best.yaml, with the settings the search ran with and long time
   * histories beside it (so that it loads) */
  iso_design *used = iso_design_clone(d);
  st = used ? iso_design_set_settings(used, &r->settings) : ISO_ENOMEM;
  if (st == ISO_OK)
    st = iso_problem_write_file(od, "best.yaml", best, used, r->x, p);
  iso_design_free(used);
  if (st != ISO_OK)
    goto done;
  if ((st = write_history(od, r)) != ISO_OK || (st = write_summary_file(od, d, r, best_path, in->verified)))
    goto done;
  double zeta[6];
  int have_damping = iso_model_get_damping(best, zeta) == ISO_OK;
  draw_pictures(&run, best, d, r, have_damping, zeta);
  /* report.md is written into memory first: report.html shows the same text */
  char *md = NULL;
  size_t md_len = 0;
  FILE *f = open_memstream(&md, &md_len);
  if (!f) {
    st = ISO_ENOMEM;
    goto done;
  }
  write_report(f, in->problem_path, best, d, r, have_damping, in->verified);
  write_environments(f, &run, p, best, r);
  if (fclose(f) != 0) {
    st = ISO_ENOMEM;
    goto done_md;
  }
  if ((st = iso__report_text_write(od, "report.md", md, md_len)) == ISO_OK)
    st = write_page(od, in, best, md);
done_md:
  free(md);
done:
  iso_model_free(best);
  return st;
}
