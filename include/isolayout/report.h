/*
 * isolayout/report.h - files that describe a layout: the pictures (PLplot,
 * SVG device) and the report of an optimize run (report.md, summary.json,
 * history.csv and the rest).  The problem file writer (best.yaml) is in
 * problem.h.
 *
 * Pictures are written to a temporary name beside path and renamed into
 * place only when complete, so a failure leaves no partial file.  PLplot
 * keeps global state: call these from one thread at a time.
 */
#ifndef ISOLAYOUT_REPORT_H
#define ISOLAYOUT_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "isolayout/design.h"
#include "isolayout/environment.h"
#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/optimize.h"
#include "isolayout/outdir.h"
#include "isolayout/problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Three views (X-Y, X-Z, Y-Z) of the isolators with their names, the CG,
 * and for every isolator whose position a variable drives, the box its
 * position can take within the bounds.  d may be NULL. */
ISO_API iso_status iso_plot_layout(const char *path, const iso_model *m, const iso_design *d);

/* Objective of every evaluation and the best so far, log scale. */
ISO_API iso_status iso_plot_convergence(const char *path, const double *history,
                                        const double *best, size_t n);

/* |T| of the six CG DOFs (translations G/G, rotations rad/s^2 per
 * length/s^2) for base input along axis input (0..2), log-log between
 * fmin and fmax, with the frequency band of each band goal of d (NULL: none)
 * shaded and the natural frequencies marked. */
ISO_API iso_status iso_plot_transmissibility(const char *path, const iso_modes *modes,
                                             const double zeta[6], int input, double fmin,
                                             double fmax, const iso_design *d);
/* The same with the hysteretic H of iso_modes_loss_matrix() (NULL: the
 * picture above), |T| from iso_transmissibility_loss(). */
ISO_API iso_status iso_plot_transmissibility_loss(const char *path, const iso_modes *modes,
                                                  const double zeta[6], const double H[6][6],
                                                  int input, double fmin, double fmax,
                                                  const iso_design *d);

/* One environment's response (environment.h): psd, the response PSDs of
 * the CG DOFs over the input PSD with each curve's GRMS in the legend;
 * half_sine and time_history, the input and the CG absolute accelerations
 * against time; sine, the steady-state amplitudes against frequency;
 * static, a bar chart of the isolators' deflections against their sway
 * space.  Same file handling as the other pictures. */
ISO_API iso_status iso_plot_environment(const char *path, const iso_model *m,
                                        const iso_environment *env, const iso_env_result *res);

/* ---- the report of an optimize run ---------------------------------- */

/* Called with one sentence per picture that could not be drawn (the run
 * goes on: the numbers are written whatever PLplot does). */
typedef void iso_report_warn_fn(void *user, const char *message);

typedef struct iso_optimize_report {
  const char *problem_path;          /* as given on the command line; shown in report.md */
  const struct iso_problem *problem; /* the problem searched (its base model, environments) */
  const iso_design *design;          /* its design section */
  const iso_optimize_result *result; /* what iso_optimize() found */
  const struct iso_robust_result *verified; /* the answer's independent yield check
                                               (iso_robust_verify), or NULL: none */
  iso_report_warn_fn *warn;          /* NULL: warnings are dropped */
  void *warn_user;
} iso_optimize_report;

/* Writes an optimize run's files into od (isolayout/outdir.h), in this
 * order: best.yaml (iso_problem_write_file), history.csv, summary.json,
 * layout.svg, convergence.svg, transmissibility_{x,y,z}.svg (with damping),
 * report.md with env_<stem>.svg per environment, report.html (report.md's
 * text, a 3D view of the best layout, its modes animating, the
 * transmissibility curves; one file that loads nothing).  Nothing is
 * printed.
 * ISO_OK; ISO_EINVAL for a NULL argument; ISO_ENOMEM; ISO_ERANGE when a
 * time history is too long for best.yaml; ISO_EIO (iso_outdir_message()
 * says why).  od stays open: the caller closes it. */
ISO_API iso_status iso_optimize_report_write(iso_outdir *od, const iso_optimize_report *in);

/* ---- the report of a modal analysis (`modes --out DIR`) --------------- */

typedef struct iso_modes_report {
  const char *problem_path;          /* as given on the command line */
  const struct iso_problem *problem; /* its model is the layout analyzed */
  const iso_modes *modes;            /* iso_modal_solve() of that model */
  iso_report_warn_fn *warn;          /* NULL: warnings are dropped */
  void *warn_user;
} iso_modes_report;

/* Writes report.md (the modes tables, as optimize's report.md has them),
 * layout.svg and report.html into od.  Status as
 * iso_optimize_report_write(); od stays open. */
ISO_API iso_status iso_modes_report_write(iso_outdir *od, const iso_modes_report *in);

/* ---- the report of `response --out DIR` ------------------------------- */

typedef struct iso_response_report {
  const char *problem_path;          /* as given on the command line */
  const struct iso_problem *problem; /* its model and environments */
  const iso_modes *modes;            /* iso_modal_solve() of its model */
  const iso_env_result *results;     /* [environment count]: iso_env_analyze() of each */
  size_t only;                       /* the one environment reported, or (size_t)-1: all */
} iso_response_report;

/* Writes report.md (each environment's CG values and isolator table, the
 * modes) and report.html (the same text, the 3D view, the modes, each
 * environment's curves) into od.  Status as iso_optimize_report_write(). */
ISO_API iso_status iso_response_report_write(iso_outdir *od, const iso_response_report *in);

/* ---- the report of `isolayout pareto` --------------------------------- */

struct iso_pareto_result;

typedef struct iso_pareto_report {
  const char *problem_path;          /* as given on the command line */
  const struct iso_problem *problem; /* the problem searched */
  const iso_design *design;          /* its design section (two objectives) */
  const struct iso_pareto_result *result; /* what iso_pareto() found */
  const iso_optimizer_settings *settings; /* the settings every search ran with */
  iso_report_warn_fn *warn;          /* NULL: warnings are dropped */
  void *warn_user;
} iso_pareto_report;

/* Writes a trade-off's files into od, in this order: best_KK.yaml for
 * every point K searched (01, 02, ...; the problem at that layout, both
 * objectives kept), pareto.csv (one row per point: its role, limit, both
 * objectives, whether it meets every goal, is dominated, is on the front,
 * its evaluations and variables), pareto.svg, report.md and report.html
 * (report.md's text, the trade-off curve, the layout of the front's
 * middle point in 3D).  Status as iso_optimize_report_write(); od stays
 * open. */
ISO_API iso_status iso_pareto_report_write(iso_outdir *od, const iso_pareto_report *in);

/* "maximize decoupling", "minimize grms of CG z in random", ... into
 * buf[n]; returns buf.  The label every pareto file uses. */
ISO_API const char *iso_objective_describe(const iso_objective_spec *o, char *buf, size_t n);

/* The summary of r as one JSON object and a newline (summary.json, and
 * `optimize --json`); best_file is the path shown for best.yaml; ver (may
 * be NULL) the independent yield check of a robust design. */
ISO_API void iso_optimize_summary_json(FILE *f, const iso_design *d,
                                       const iso_optimize_result *r, const char *best_file,
                                       const struct iso_robust_result *ver);

/* ---- JSON values (RFC 8259), as every report and the CLI write them ------- */
/* A string literal: quotes, backslashes and control bytes escaped; "</" is
 * written "<\/" so the value may sit inside an HTML <script> block. */
ISO_API void iso_report_json_string(FILE *f, const char *s);
/* %.17g (it reads back to the same double), or null for a non-finite v. */
ISO_API void iso_report_json_number(FILE *f, double v);
/* [v0, v1, ...] with iso_report_json_number(). */
ISO_API void iso_report_json_array(FILE *f, const double *v, size_t n);

#ifdef __cplusplus
}
#endif
#endif
