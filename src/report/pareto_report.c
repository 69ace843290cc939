/*
 * pareto_report.c - the files of `isolayout pareto` (isolayout/report.h):
 * best_KK.yaml per point, pareto.csv, pareto.svg (plot_pareto.c),
 * report.md and report.html (html_page.c) from an iso_pareto_result
 * (isolayout/pareto.h).  Nothing here depends on the clock: the same
 * result gives the same bytes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/modal.h"
#include "isolayout/pareto.h"
#include "isolayout/report.h"
#include "plot_int.h"
#include "report_int.h"

const char *iso_objective_describe(const iso_objective_spec *o, char *buf, size_t n)
{
  const iso_goal *g = &o->measure;
  int len = snprintf(buf, n, "%s %s", o->maximize ? "maximize" : "minimize", o->quantity);
  if (len < 0 || (size_t)len >= n || o->kind != ISO_OBJ_MEASURE)
    return buf;
  char *p = buf + len;
  size_t room = n - (size_t)len;
  if (g->kind == ISO_GOAL_TARGET) {
    snprintf(p, room, " of mode %d", g->mode + 1);
  } else if (g->kind == ISO_GOAL_BAND) {
    snprintf(p, room, " of DOF %s", iso_dof_name(g->dof));
  } else if (g->kind == ISO_GOAL_DECOUPLING && g->dofs != 0x3f) {
    int k = snprintf(p, room, " of");
    for (int d = 0; d < 6 && k >= 0 && (size_t)k < room; d++)
      if ((g->dofs >> d) & 1u)
        k += snprintf(p + k, room - (size_t)k, " %s", iso_dof_name(d));
  } else if (g->kind >= ISO_GOAL_GRMS) {
    char where[96] = "";
    if (g->has_at)
      snprintf(where, sizeof where, " at (%g, %g, %g)%s%s", g->at[0], g->at[1], g->at[2],
               g->axis >= 0 ? " along " : "", g->axis >= 0 ? iso_dof_name(g->axis) : "");
    else if (g->dof >= 0)
      snprintf(where, sizeof where, " of CG %s", iso_dof_name(g->dof));
    if (g->kind == ISO_GOAL_TRANSMISSIBILITY)
      snprintf(p, room, "%s at %g Hz, input %s", where, g->at_hz, iso_dof_name(g->input));
    else if (g->kind == ISO_GOAL_MOUNT_FORCE)
      snprintf(p, room, "%s%s%s%s in %s", g->isolator[0] ? " of " : "", g->isolator,
               g->axis >= 0 ? " along local " : "", g->axis >= 0 ? iso_dof_name(g->axis) : "",
               g->environment);
    else
      snprintf(p, room, "%s in %s", where, g->environment);
  }
  return buf;
}

static const char *role_name(const iso_pareto_point *p)
{
  return p->anchor == 1 ? "objective 1 alone" : p->anchor == 2 ? "objective 2 alone" : "limited";
}

/* -1: goals not met (or not measurable), 0: dominated, 1: on the front. */
static int point_kind(const iso_pareto_point *p)
{
  if (!p->satisfied || !isfinite(p->value[0]) || !isfinite(p->value[1]))
    return -1;
  return p->dominated ? 0 : 1;
}

/* ---- files --------------------------------------------------------------- */

static iso_status write_points(iso_outdir *od, const iso_pareto_report *in, iso_model *m,
                               iso_design *used)
{
  const iso_pareto_result *r = in->result;
  for (size_t i = 0; i < r->n_points; i++) {
    char name[32];
    snprintf(name, sizeof name, "best_%02zu.yaml", i + 1);
    iso_status st = iso_design_apply(used, r->point[i].x, m);
    if (st == ISO_OK)
      st = iso_problem_write_file(od, name, m, used, r->point[i].x, in->problem);
    if (st != ISO_OK)
      return st;
  }
  return ISO_OK;
}

static void csv_number(FILE *f, double v)
{
  if (isfinite(v))
    fprintf(f, ",%.17g", v);
  else
    fputs(",", f);
}

static iso_status write_csv(iso_outdir *od, const iso_pareto_report *in)
{
  const iso_pareto_result *r = in->result;
  iso_outfile *of = NULL;
  if (iso_outdir_begin(od, "pareto.csv", &of) != ISO_OK)
    return ISO_EIO;
  FILE *f = iso_outfile_stream(of);
  fputs("point,role,limit,objective_1,objective_2,goals_met,dominated,front,evaluations", f);
  for (size_t v = 0; v < r->n; v++)
    fprintf(f, ",%s", iso_design_variable(in->design, v)->name);
  fputc('\n', f);
  for (size_t i = 0; i < r->n_points; i++) {
    const iso_pareto_point *p = &r->point[i];
    fprintf(f, "%zu,%s", i + 1, role_name(p));
    csv_number(f, p->epsilon);
    csv_number(f, p->value[0]);
    csv_number(f, p->value[1]);
    fprintf(f, ",%d,%d,%d,%zu", p->satisfied, p->dominated, point_kind(p) == 1, p->evaluations);
    for (size_t v = 0; v < r->n; v++)
      csv_number(f, p->x[v]);
    fputc('\n', f);
  }
  return iso_outfile_end(of, 1) == ISO_OK ? ISO_OK : ISO_EIO;
}

/* ---- report.md ----------------------------------------------------------- */

static void md_list(FILE *f, const iso_pareto_result *r, int kind, const char *what)
{
  size_t count = 0;
  for (size_t i = 0; i < r->n_points; i++)
    count += point_kind(&r->point[i]) == kind;
  if (!count)
    return;
  fprintf(f, "- %s: point%s", what, count > 1 ? "s" : "");
  for (size_t i = 0, k = 0; i < r->n_points; i++)
    if (point_kind(&r->point[i]) == kind)
      fprintf(f, "%s %zu", k++ ? "," : "", i + 1);
  fputs(" (removed from the front).\n", f);
}

/* The front's middle point by objective 1 (the page's 3D view), or the
 * first point when there is no front. */
static size_t shown_point(const iso_pareto_result *r)
{
  size_t nf = 0, want, k = 0;
  for (size_t i = 0; i < r->n_points; i++)
    nf += point_kind(&r->point[i]) == 1;
  if (!nf)
    return 0;
  want = nf / 2;
  for (size_t i = 0; i < r->n_points; i++) {
    if (point_kind(&r->point[i]) != 1)
      continue;
    size_t rank = 0;
    for (size_t j = 0; j < r->n_points; j++)
      rank += point_kind(&r->point[j]) == 1 && r->point[j].value[0] < r->point[i].value[0];
    if (rank == want)
      return i;
    k = i;
  }
  return k;
}

static void write_md(FILE *f, const iso_pareto_report *in, const char names[2][160])
{
  const iso_pareto_result *r = in->result;
  const iso_optimizer_settings *s = in->settings;
  fprintf(f, "# isolayout pareto: %s\n\n", in->problem_path);
  fprintf(f, "Objective 1: %s.  \nObjective 2: %s.\n\n", names[0], names[1]);
  fprintf(f, "Epsilon-constraint method (docs/optimizer.md \"Two objectives\"): objective %zu "
             "searched, objective %zu held under a limit spread evenly between the two "
             "anchors (each objective searched alone).  Every point is a full search "
             "(algorithm %s, at most %zu evaluations", 2 - r->limited, r->limited + 1,
          s->algorithm, s->max_evaluations);
  if (s->max_seconds > 0)
    fprintf(f, " or %g s", s->max_seconds);
  fprintf(f, ", seed %lu), every goal of the design still applies.\n\n", s->seed);
  fprintf(f, "%zu points searched, %zu evaluations: %zu on the front, %zu dominated, %zu "
             "not meeting every goal.%s\n\n",
          r->n_points, r->evaluations, r->n_front, r->n_dominated, r->n_unsatisfied,
          r->interrupted ? "  Interrupted: the points after it were not searched." : "");
  md_list(f, r, 0, "dominated");
  md_list(f, r, -1, "not meeting every goal");
  fprintf(f, "\nreport.html shows point %zu (the middle of the front by objective 1) in 3D.\n",
          shown_point(r) + 1);
  fputs("\n![trade-off](pareto.svg)\n\n## Points\n\n", f);
  fputs("| point | role | limit | objective 1 | objective 2 | front | evaluations | file |\n", f);
  fputs("|---|---|---|---|---|---|---|---|\n", f);
  for (size_t i = 0; i < r->n_points; i++) {
    const iso_pareto_point *p = &r->point[i];
    int k = point_kind(p);
    fprintf(f, "| %zu | %s | ", i + 1, role_name(p));
    if (isfinite(p->epsilon))
      fprintf(f, "%.6g", p->epsilon);
    else
      fputs("-", f);
    fprintf(f, " | %.6g | %.6g | %s | %zu | best_%02zu.yaml |\n", p->value[0], p->value[1],
            k == 1 ? "yes" : k == 0 ? "dominated" : "goals not met", p->evaluations, i + 1);
  }
  fputs("\n## Variables\n\n| point |", f);
  for (size_t v = 0; v < r->n; v++)
    fprintf(f, " %s |", iso_design_variable(in->design, v)->name);
  fputs("\n|---|", f);
  for (size_t v = 0; v < r->n; v++)
    fputs("---|", f);
  fputc('\n', f);
  for (size_t i = 0; i < r->n_points; i++) {
    fprintf(f, "| %zu |", i + 1);
    for (size_t v = 0; v < r->n; v++)
      fprintf(f, " %.6g |", r->point[i].x[v]);
    fputc('\n', f);
  }
}

/* ---- report.html --------------------------------------------------------- */

static iso_status write_page(iso_outdir *od, const iso_pareto_report *in, iso_model *m,
                             const char *md, const char names[2][160])
{
  const iso_pareto_result *r = in->result;
  size_t n = r->n_points, k = 0;
  double *v = malloc(2 * (n ? n : 1) * sizeof *v);
  int *front = malloc((n ? n : 1) * sizeof *front);
  size_t *label = malloc((n ? n : 1) * sizeof *label);
  iso_modal_work *w = iso_modal_work_new();
  iso_modes modes;
  iso_status st = v && front && label && w ? ISO_OK : ISO_ENOMEM;
  if (st == ISO_OK)
    st = iso_design_apply(in->design, r->point[shown_point(r)].x, m);
  if (st == ISO_OK) {
    for (size_t i = 0; i < n; i++) {
      if (point_kind(&r->point[i]) < 0)
        continue;
      v[k] = r->point[i].value[0];
      v[n + k] = r->point[i].value[1];
      front[k] = point_kind(&r->point[i]) == 1;
      label[k++] = i + 1;
    }
    iso__html_pareto pa = {k, {names[0], names[1]}, {v, v + n}, front, label};
    const iso_modes *mp = iso_modal_solve(w, m, &modes) == ISO_OK ? &modes : NULL;
    const char *mname = iso_model_name(m);
    char title[256];
    snprintf(title, sizeof title, "isolayout pareto: %s", mname[0] ? mname : in->problem_path);
    iso__html_page pg = {title, md, m, in->design, mp, NULL, 0, NULL, NULL, NULL, &pa};
    st = iso__html_page_write(od, "report.html", &pg);
  }
  iso_modal_work_free(w);
  free(v);
  free(front);
  free(label);
  return st;
}

static void draw(iso_outdir *od, const iso_pareto_report *in, const char names[2][160])
{
  const iso_pareto_result *r = in->result;
  size_t n = r->n_points;
  double *v = malloc(2 * (n ? n : 1) * sizeof *v);
  int *kind = malloc((n ? n : 1) * sizeof *kind);
  size_t *label = malloc((n ? n : 1) * sizeof *label);
  char pic[ISO_OUTDIR_PATH_MAX + ISO_OUTDIR_NAME_MAX + 2];
  iso_status st = v && kind && label ? ISO_OK : ISO_ENOMEM;
  if (st == ISO_OK && iso_outdir_claim(od, "pareto.svg", pic, sizeof pic) != ISO_OK)
    st = ISO_EIO;
  if (st == ISO_OK) {
    for (size_t i = 0; i < n; i++) {
      v[i] = r->point[i].value[0];
      v[n + i] = r->point[i].value[1];
      kind[i] = point_kind(&r->point[i]);
      label[i] = i + 1;
    }
    st = iso__plot_pareto(pic, v, v + n, kind, label, n, names[0], names[1]);
  }
  if (st != ISO_OK && in->warn)
    in->warn(in->warn_user, "could not draw pareto.svg");
  free(v);
  free(kind);
  free(label);
}

iso_status iso_pareto_report_write(iso_outdir *od, const iso_pareto_report *in)
{
  if (!od || !in || !in->problem || !in->design || !in->result || !in->settings ||
      in->result->n_points == 0 || iso_design_objective_count(in->design) != 2)
    return ISO_EINVAL;
  char names[2][160];
  for (size_t k = 0; k < 2; k++)
    iso_objective_describe(iso_design_objective_at(in->design, k), names[k], sizeof names[k]);
  iso_model *m = iso_model_clone(iso_problem_model(in->problem));
  iso_design *used = iso_design_clone(in->design);
  char *md = NULL;
  size_t md_len = 0;
  iso_status st = m && used ? iso_design_set_settings(used, in->settings) : ISO_ENOMEM;
  if (st == ISO_OK)
    st = write_points(od, in, m, used);
  if (st == ISO_OK)
    st = write_csv(od, in);
  if (st == ISO_OK) {
    draw(od, in, names);
    FILE *f = open_memstream(&md, &md_len);
    if (!f)
      st = ISO_ENOMEM;
    else {
      write_md(f, in, names);
      if (fclose(f) != 0)
        st = ISO_ENOMEM;
    }
  }
  if (st == ISO_OK)
    st = iso__report_text_write(od, "report.md", md, md_len);
  if (st == ISO_OK)
    st = write_page(od, in, m, md, names);
  free(md);
  iso_design_free(used);
  iso_model_free(m);
  return st;
}
