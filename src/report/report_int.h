/*
 * report_int.h - helpers the report writers share (not API): JSON values
 * and the warning callback of a report run.
 */
#ifndef ISOLAYOUT_REPORT_INT_H
#define ISOLAYOUT_REPORT_INT_H

#include <stddef.h>
#include <stdio.h>

#include "isolayout/design.h"
#include "isolayout/environment.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/outdir.h"
#include "isolayout/report.h"

/* The JSON writers (report_text.c) are public, iso_report_json_*() in
 * isolayout/report.h, for the CLI too; the report's files call them by
 * these short names. */
#define iso__json_string iso_report_json_string
#define iso__json_number iso_report_json_number
#define iso__json_array iso_report_json_array
/* Writes DIR/name holding the n bytes of text.  ISO_OK or ISO_EIO. */
iso_status iso__report_text_write(iso_outdir *od, const char *name, const char *text, size_t n);
/* s with &, <, >, " and ' as HTML entities. */
void iso__html_text(FILE *f, const char *s);

/* The modes tables of report.md: frequency, assigned DOF and KED shares;
 * mode shapes; effective modal masses (optimize_report.c). */
void iso__report_md_modes(FILE *f, const iso_modes *md, const int assign[6]);
/* With a crank axis: the torque roll axis, the roll mode's share of
 * rotation about it, the KED table in the tra frame and the elastic
 * centre (optimize_report.c); nothing without one. */
void iso__report_md_tra(FILE *f, const iso_model *m, const iso_modes *md);

/* report.html (html_page.c): markdown is the report's text exactly as
 * written to report.md; the page shows it as HTML beside a 3D view of
 * model, the modes animating and the transmissibility curves. */
/* A sweep's cases for the page's histograms and scatters (sweep_page.c):
 * f[j][r] the frequency j+1 of row r (NaN for a failed case), param[c][r]
 * the value of parameter c. */
typedef struct iso__html_sweep {
  size_t n_rows;
  const double *f[6];           /* [6][n_rows] */
  size_t n_param;
  const char *const *param_name; /* [n_param] */
  const double *const *param;   /* [n_param][n_rows] */
} iso__html_sweep;

/* A trade-off's points for the page's curve (pareto_report.c): v[k][i]
 * objective k of point i, front[i] 1 on the front, 0 dominated (points
 * that do not meet every goal are left out by the caller). */
typedef struct iso__html_pareto {
  size_t n;
  const char *name[2];   /* the objectives' axis labels */
  const double *v[2];    /* [2][n] */
  const int *front;      /* [n] */
  const size_t *label;   /* [n] the point numbers (1-based) */
} iso__html_pareto;

typedef struct iso__html_page {
  const char *title;        /* the page's title (user text: escaped) */
  const char *markdown;     /* report.md's text */
  const iso_model *model;   /* the layout shown */
  const iso_design *design; /* NULL: no bounds boxes, no bands */
  const iso_modes *modes;   /* NULL: no modes, no curves */
  const int *assignment;    /* [6] mode -> DOF, or NULL: iso_assign_modes() */
  size_t n_env;             /* environments whose curves are drawn (response) */
  const iso_environment *const *env;  /* [n_env] */
  const iso_env_result *const *env_res; /* [n_env], their results */
  const iso__html_sweep *sweep; /* NULL, or a sweep's cases (summary pages) */
  const iso__html_pareto *pareto; /* NULL, or a trade-off's points (pareto) */
} iso__html_page;

/* Writes DIR/name.  ISO_OK or ISO_EIO (iso_outdir_message() says why). */
iso_status iso__html_page_write(iso_outdir *od, const char *name, const iso__html_page *pg);

#endif
