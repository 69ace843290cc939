/*
 * isolayout/report.h - files that describe a layout: the pictures (PLplot,
 * SVG device) and the report of an optimize run (report.md, summary.json,
 * history.csv and the rest), and the summary of a sweep's results
 * (summary.md, with its baseline check).  The problem file writer (best.yaml) is in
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
#include "isolayout/sweep.h"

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

/* ---- the report of a sweep (src/report/sweep_report.c) -------------- */

typedef struct iso_sweep_summary {
  size_t cases, ok, unmet, failed;
  int tolerance;           /* the sweep is a tolerance study */
  double yield;            /* ok / cases: every goal met */
  double yield_lo, yield_hi; /* Wilson score 95 % interval of the yield */
  long worst_case;         /* case with the largest objective, -1 if none */
  double worst_objective;
  int have_baseline;
  size_t baseline_changed; /* cases whose outcome differs from the baseline's */
  size_t baseline_missing; /* cases in only one of the two runs */
} iso_sweep_summary;

/* Reads dir/results.csv (and baseline_dir/results.csv when baseline_dir is
 * not NULL) and writes dir/summary.md: the outcomes, the yield (tolerance
 * studies), the goals, the worst case (largest objective), min / p5 / p50 /
 * p95 / max of every parameter and output column, the share of ok cases in
 * each quarter of every parameter, the most common reasons and the
 * baseline comparison; plus the pictures frequencies.svg (a histogram per
 * mode) and scatter_<column>.svg (the first three parameters against the
 * six frequencies).  The changed cases also go to
 * dir/baseline_changes.csv.  The same results give the same bytes.  OUT:
 * *sum (may be NULL); message (may be NULL) says what went wrong.  Returns
 * ISO_OK, ISO_EBUSY (a run holds dir), ISO_EIO (a file cannot be read or
 * written, or results.csv is not a sweep's), ISO_ENOMEM.  A picture
 * that cannot be drawn is left out and noted in summary.md. */
ISO_API iso_status iso_sweep_report(const iso_sweep *s, const char *dir,
                                    const char *baseline_dir, iso_sweep_summary *sum,
                                    char *message, size_t message_size);

/* ---- the baseline of a sweep's report (src/report/sweep_baseline.c) -- */

/* What a --baseline directory holds, against this sweep. */
typedef struct iso_sweep_baseline {
  size_t cases;                   /* rows of its results.csv */
  int same;                       /* 1: its sweep.id names this sweep (fingerprint and
                                     case count) and it holds as many cases */
  int has_id;                     /* its sweep.id could be read */
  unsigned long long fingerprint; /* what its sweep.id says (when has_id) */
  size_t id_cases;                /* the case count its sweep.id says (when has_id) */
  char warning[1024];             /* when not same: one sentence starting with the
                                     directory, how it differs and that it is compared
                                     all the same */
} iso_sweep_baseline;

/* Checks a baseline directory before a run, so that a typo or a wrong
 * directory does not cost the whole sweep: baseline_dir/results.csv must
 * be a sweep's results (the header and every row read as
 * iso_sweep_report() reads them).  A baseline of another sweep is not an
 * error: the outcomes are compared case by case all the same, and
 * iso_sweep_report() writes out->warning into summary.md.  OUT: *out (may
 * be NULL); message (may be NULL) says what is wrong.  Returns ISO_OK;
 * ISO_ENOTFOUND (no such directory or no results.csv in it); ISO_EIO (it
 * cannot be read); ISO_EPARSE (it is not a sweep's results.csv);
 * ISO_EINVAL; ISO_ENOMEM. */
ISO_API iso_status iso_sweep_baseline_check(const iso_sweep *s, const char *baseline_dir,
                                            iso_sweep_baseline *out, char *message,
                                            size_t message_size);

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
