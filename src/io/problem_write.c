/*
 * problem_write.c - a model, its design and its environments back to a
 * problem file (see isolayout/report.h).  Every number is written with
 * %.17g, which reads back to the same double, so the written file
 * re-analyzes to the same modes and responses bit for bit.
 *
 * A time history of more than INLINE_SAMPLES samples is not inlined when
 * the file is written into an output directory (iso_problem_write_file):
 * its samples go to history_<stem>.csv beside it, each number in the
 * shortest form that reads back to the same double, and the environment
 * names that file.  A record inlined whole would pass the reader's node or
 * size limits long before the CSV reader's, and the file would not load.
 * The file keeps the problem's named frames (frames:).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/outdir.h"
#include "isolayout/problem.h"
#include "model_int.h"

#define INLINE_SAMPLES 4096

/* A YAML double-quoted string.  Escaped: the quote and backslash, C0
 * controls and DEL (\xNN), and the code points YAML would not keep as they
 * are inside quotes (C1 controls, U+2028, U+2029, U+FEFF: \uNNNN).  Other
 * bytes, UTF-8 or not, are copied. */
static void quote(FILE *f, const char *s)
{
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p == '"' || *p == '\\') {
      fprintf(f, "\\%c", *p);
    } else if (*p < 0x20 || *p == 0x7f) {
      fprintf(f, "\\x%02x", *p);
    } else if (p[0] == 0xc2 && p[1] >= 0x80 && p[1] <= 0x9f) {
      fprintf(f, "\\u%04x", p[1]);
      p++;
    } else if (p[0] == 0xe2 && p[1] == 0x80 && (p[2] == 0xa8 || p[2] == 0xa9)) {
      fprintf(f, "\\u%04x", 0x2000 | (p[2] - 0x80));
      p += 2;
    } else if (p[0] == 0xef && p[1] == 0xbb && p[2] == 0xbf) {
      fputs("\\ufeff", f);
      p += 2;
    } else {
      fputc(*p, f);
    }
  }
  fputc('"', f);
}

static void vec(FILE *f, const double *v, size_t n)
{
  fputc('[', f);
  for (size_t i = 0; i < n; i++)
    fprintf(f, "%s%.17g", i ? ", " : "", v[i]);
  fputc(']', f);
}

/* A decoupling goal's frame in the reader's form (frame_read.c). */
static void write_frame(FILE *f, const iso_frame *fr)
{
  if (fr->kind != ISO_FRAME_AXES) {
    fputs(iso_frame_kind_name(fr->kind), f);
    return;
  }
  fputs("{axes: [", f);
  for (int i = 0; i < 3; i++) {
    fputs(i ? ", " : "", f);
    vec(f, fr->axes[i], 3);
  }
  fputs("], origin: ", f);
  if (fr->has_origin)
    vec(f, fr->origin, 3);
  else
    fputs("cg", f);
  fputs("}", f);
}

/* The bits set in mask (bit j for j < 6) as a YAML list: mode numbers
 * j + 1, or with dof_names the DOFs' names. */
static void write_mask(FILE *f, unsigned mask, int dof_names)
{
  fprintf(f, "[");
  int first = 1;
  for (int j = 0; j < 6; j++)
    if ((mask >> j) & 1u) {
      if (dof_names)
        fprintf(f, "%s%s", first ? "" : ", ", iso_dof_name(j));
      else
        fprintf(f, "%s%d", first ? "" : ", ", j + 1);
      first = 0;
    }
  fprintf(f, "]");
}

/* band: the DOF or the modes, then the band. */
static void write_band_keys(FILE *f, const iso_goal *g, int limit)
{
  if (g->dof >= 0) {
    fprintf(f, "dof: %s", iso_dof_name(g->dof));
  } else if (g->modes == 0x3f) {
    fprintf(f, "modes: all");
  } else {
    fprintf(f, "modes: ");
    write_mask(f, g->modes, 0);
  }
  if (limit)
    fprintf(f, ", min_hz: %.17g, max_hz: %.17g", g->min_hz, g->max_hz);
}

/* decoupling: the fraction, the DOFs unless all, the frame unless the
 * model's. */
static void write_decoupling_keys(FILE *f, const iso_goal *g, int limit)
{
  if (limit)
    fprintf(f, "min_fraction: %.17g", g->min_fraction);
  if (g->dofs != 0x3f) {
    fprintf(f, "%sdofs: ", limit ? ", " : "");
    write_mask(f, g->dofs, 1);
  }
  if (g->frame.kind != ISO_FRAME_MODEL) {
    fprintf(f, "%sframe: ", limit || g->dofs != 0x3f ? ", " : "");
    write_frame(f, &g->frame);
  }
}

/* The response goals (grms, peak_acceleration, sway, isolator_load,
 * static_deflection, transmissibility): the environment or the input,
 * where the response is taken, and its limit. */
static void write_response_keys(FILE *f, const iso_goal *g, int limit)
{
  if (g->kind == ISO_GOAL_TRANSMISSIBILITY) {
    fprintf(f, "input: %s, at_hz: %.17g", iso_dof_name(g->input), g->at_hz);
  } else {
    fprintf(f, "environment: ");
    quote(f, g->environment);
  }
  if (g->has_at) {
    fprintf(f, ", at: ");
    vec(f, g->at, 3);
    if (g->axis >= 0)
      fprintf(f, ", axis: %s", iso_dof_name(g->axis));
  } else if (g->dof >= 0) {
    fprintf(f, ", dof: %s", iso_dof_name(g->dof));
  }
  if (limit)
    fprintf(f, ", %s: %.17g",
            g->kind == ISO_GOAL_PEAK_ACCELERATION ? "max_g"
            : g->kind == ISO_GOAL_SWAY || g->kind == ISO_GOAL_ISOLATOR_LOAD
                ? "max_fraction"
                : "max",
            g->max);
}

/* mount_force, transmitted_force: the environment, the isolator and the
 * axis when one is named, the limit. */
static void write_force_keys(FILE *f, const iso_goal *g, int limit)
{
  fprintf(f, "environment: ");
  quote(f, g->environment);
  if (g->isolator[0]) {
    fprintf(f, ", isolator: ");
    quote(f, g->isolator);
  }
  if (g->axis >= 0)
    fprintf(f, ", axis: %s", iso_dof_name(g->axis));
  if (limit)
    fprintf(f, ", max: %.17g", g->max);
}

/* The keys of a goal after its kind; an objective's measure (limit 0)
 * has no limit. */
static void write_goal_keys(FILE *f, const iso_goal *g, int limit)
{
  switch (g->kind) {
  case ISO_GOAL_BAND:
    write_band_keys(f, g, limit);
    break;
  case ISO_GOAL_TARGET:
    fprintf(f, "mode: %d", g->mode + 1);
    if (limit)
      fprintf(f, ", hz: %.17g, tolerance: %.17g", g->hz, g->tolerance);
    break;
  case ISO_GOAL_DECOUPLING:
    write_decoupling_keys(f, g, limit);
    break;
  case ISO_GOAL_SEPARATION:
    if (limit)
      fprintf(f, "min_ratio: %.17g", g->min_ratio);
    break;
  case ISO_GOAL_TRA:
    if (limit)
      fprintf(f, "min_fraction: %.17g", g->min_fraction);
    break;
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
  case ISO_GOAL_SWAY:
  case ISO_GOAL_ISOLATOR_LOAD:
  case ISO_GOAL_STATIC_DEFLECTION:
  case ISO_GOAL_TRANSMISSIBILITY:
    write_response_keys(f, g, limit);
    break;
  case ISO_GOAL_MOUNT_FORCE:
  case ISO_GOAL_TRANSMITTED_FORCE:
    write_force_keys(f, g, limit);
    break;
  case ISO_GOAL_KIND_COUNT:
    break;
  }
}

static void write_goal(FILE *f, const iso_goal *g)
{
  fprintf(f, "    - {%s: {", iso_goal_kind_name(g->kind));
  write_goal_keys(f, g, 1);
  fprintf(f, ", weight: %.17g, hard: %s}}\n", g->weight, g->hard ? "true" : "false");
}

/* `objective: {maximize|minimize: QUANTITY, keys}`: the reader's form. */
static void write_objective(FILE *f, const iso_objective_spec *o, const char *lead)
{
  fprintf(f, "%s{%s: %s", lead, o->maximize ? "maximize" : "minimize", o->quantity);
  const iso_goal *g = &o->measure;
  int keys = o->kind == ISO_OBJ_MEASURE && g->kind != ISO_GOAL_SEPARATION &&
             !(g->kind == ISO_GOAL_DECOUPLING && g->dofs == 0x3f);
  if (keys) {
    fputs(", ", f);
    write_goal_keys(f, g, 0);
  }
  fputs("}\n", f);
}

/* ---- parts ------------------------------------------------------------------ */

static void write_catalog(FILE *f, const iso_design *d)
{
  fprintf(f, "catalog:\n");
  for (size_t i = 0; i < d->n_part; i++) {
    const iso_part *p = &d->part[i];
    fprintf(f, "  - {part: ");
    quote(f, p->name);
    if (p->fields & ISO_PART_STIFFNESS) {
      fprintf(f, ", stiffness: ");
      vec(f, p->stiffness, 3);
    }
    if (p->fields & ISO_PART_RATED_LOAD)
      fprintf(f, ", rated_load: %.17g", p->rated_load);
    if (p->fields & ISO_PART_SWAY_SPACE)
      fprintf(f, ", sway_space: %.17g", p->sway_space);
    if (p->fields & ISO_PART_STATIC_STIFFNESS) {
      fprintf(f, ", static_stiffness: ");
      vec(f, p->static_stiffness, 3);
    }
    if (p->fields & ISO_PART_DYNAMIC_FACTOR)
      fprintf(f, ", dynamic_factor: %.17g", p->dynamic_factor);
    if (p->fields & ISO_PART_LOSS_FACTOR)
      fprintf(f, ", loss_factor: %.17g", p->loss_factor);
    fprintf(f, "}\n");
  }
}

/* Whether a continuous variable of d drives field f of isolator i. */
static int driven(const iso_design *d, size_t i, iso_field f)
{
  for (size_t v = 0; v < d->n_var; v++)
    for (size_t l = 0; l < d->var[v].n_links; l++)
      if (d->var[v].links[l].isolator == i && d->var[v].links[l].field == f)
        return 1;
  return 0;
}

/* The catalog part isolator i is, when every field the part sets holds the
 * part's value (a stiffness a continuous variable drives excepted: the
 * variable's start sets it again), so that `part:` reads back to the same
 * isolator; NULL otherwise (the fields are written instead). */
static const iso_part *part_of(const iso_design *d, const iso_model *m, size_t i)
{
  const iso_mount *mt = &m->iso[i];
  const iso_part *p = NULL;
  for (size_t k = 0; d && mt->part[0] && k < d->n_part; k++)
    if (strcmp(d->part[k].name, mt->part) == 0)
      p = &d->part[k];
  if (!p)
    return NULL;
  unsigned fl = p->fields;
  for (int l = 0; l < 3; l++) {
    if ((fl & ISO_PART_STIFFNESS) && mt->k[l] != p->stiffness[l] &&
        !driven(d, i, (iso_field)(ISO_FIELD_KX + l)))
      return NULL;
    if ((fl & ISO_PART_STATIC_STIFFNESS) && (!mt->has_ks || mt->ks[l] != p->static_stiffness[l]))
      return NULL;
  }
  if (((fl & ISO_PART_RATED_LOAD) && mt->rated_load != p->rated_load) ||
      ((fl & ISO_PART_SWAY_SPACE) && mt->sway_space != p->sway_space) ||
      ((fl & ISO_PART_DYNAMIC_FACTOR) && (mt->has_ks || mt->dyn_factor != p->dynamic_factor)) ||
      ((fl & ISO_PART_LOSS_FACTOR) && mt->loss != p->loss_factor))
    return NULL;
  return p;
}

/* `- {name, parts, set, start}` of each discrete variable; the start is
 * the part m's isolators are. */
static void write_discrete(FILE *f, const iso_design *d, const iso_model *m)
{
  for (size_t k = 0; k < d->n_disc; k++) {
    const iso_disc_int *v = &d->disc[k];
    size_t start = v->start;
    for (size_t j = 0; j < v->n_parts; j++)
      if (strcmp(d->part[v->parts[j]].name, m->iso[v->iso[0]].part) == 0)
        start = j;
    fprintf(f, "    - {name: ");
    quote(f, v->name);
    fprintf(f, ", parts: [");
    for (size_t j = 0; j < v->n_parts; j++) {
      fputs(j ? ", " : "", f);
      quote(f, d->part[v->parts[j]].name);
    }
    fprintf(f, "], set: [");
    for (size_t j = 0; j < v->n_iso; j++) {
      fputs(j ? ", " : "", f);
      quote(f, m->iso[v->iso[j]].name);
    }
    fprintf(f, "], start: ");
    quote(f, d->part[v->parts[start]].name);
    fprintf(f, "}\n");
  }
}

static void write_design(FILE *f, const iso_design *d, const double *x, const iso_model *m)
{
  fprintf(f, "design:\n  variables:\n");
  write_discrete(f, d, m);
  for (size_t i = 0; i < d->n_var; i++) {
    const iso_var_int *v = &d->var[i];
    fprintf(f, "    - {name: ");
    quote(f, v->name);
    fprintf(f, ", set: [");
    int first = 1;
    for (size_t l = 0; l < v->n_links; l++)
      if (v->set_text[l]) {
        if (!first)
          fputs(", ", f);
        quote(f, v->set_text[l]);
        first = 0;
      }
    fprintf(f, "], bounds: [%.17g, %.17g], start: %.17g}\n", v->lo, v->hi,
            x ? x[i] : v->start);
  }
  fprintf(f, "  goals:\n");
  for (size_t g = 0; g < d->n_goal; g++)
    write_goal(f, &d->goal[g]);
  if (d->n_objectives == 2) {
    fputs("  objective:\n", f);
    for (size_t i = 0; i < 2; i++)
      write_objective(f, &d->objectives[i], "    - ");
  } else if (d->objective.kind != ISO_OBJ_NONE) {
    write_objective(f, &d->objective, "  objective: ");
  }
  const iso_robust_spec *r = &d->robust;
  if (r->enabled)
    fprintf(f, "  robust: {stiffness: %.17g, mass: %.17g, cg: %.17g, distribution: %s, "
               "samples: %zu, seed: %lu, min_yield: %.17g, smoothing: %.17g, "
               "verify_samples: %zu}\n",
            r->stiffness, r->mass, r->cg, r->uniform ? "uniform" : "normal", r->samples,
            r->seed, r->min_yield, r->smoothing, r->verify_samples);
  const iso_optimizer_settings *o = &d->opt;
  fprintf(f, "  optimizer: {algorithm: ");
  quote(f, o->algorithm);
  if (o->local_algorithm[0]) {
    fprintf(f, ", local_algorithm: ");
    quote(f, o->local_algorithm);
  }
  fprintf(f, ", max_evaluations: %zu, max_seconds: %.17g, seed: %lu, margin: %.17g",
          o->max_evaluations, o->max_seconds, o->seed, o->margin);
  if (d->n_disc)
    fprintf(f, ", max_combinations: %zu", o->max_combinations ? o->max_combinations : 256);
  fprintf(f, "}\n");
}

/* rotation (and rotation_order unless zyx), or axes: the rows of R^T, R
 * the whole local->body rotation (axes composed with any angles). */
static void write_orientation(FILE *f, const iso_mount *mt)
{
  if (!mt->has_axes) {
    fprintf(f, ", rotation: ");
    vec(f, mt->rot, 3);
    if (mt->rot_order != ISO_ROT_ZYX)
      fprintf(f, ", rotation_order: %s", iso_rotation_order_name(mt->rot_order));
    return;
  }
  double R[3][3];
  iso__mount_rotation(mt, R);
  fprintf(f, ", axes: [");
  for (int l = 0; l < 3; l++) {
    double row[3] = {R[0][l], R[1][l], R[2][l]};
    fputs(l ? ", " : "", f);
    vec(f, row, 3);
  }
  fputc(']', f);
}

static void write_mount_model(FILE *f, const iso_mount *mt, unsigned part_fields)
{
  if (part_fields & (ISO_PART_STATIC_STIFFNESS | ISO_PART_DYNAMIC_FACTOR)) {
  } else if (mt->has_ks) {
    fprintf(f, ", static_stiffness: ");
    vec(f, mt->ks, 3);
  } else if (mt->dyn_factor > 0) {
    fprintf(f, ", dynamic_factor: %.17g", mt->dyn_factor);
  }
  if (mt->loss > 0 && !(part_fields & ISO_PART_LOSS_FACTOR))
    fprintf(f, ", loss_factor: %.17g", mt->loss);
}

iso_status iso_problem_write(FILE *f, const iso_model *m, const iso_design *d, const double *x)
{
  fprintf(f, "# Written by isolayout.\n");
  if (m->name && m->name[0]) {
    fprintf(f, "name: ");
    quote(f, m->name);
    fputc('\n', f);
  }
  fprintf(f, "units: %s\n", iso_units_name(m->units));
  if (m->units == ISO_UNITS_IN_LBF)
    fprintf(f, "gravity: %.17g\n", m->gravity);
  fprintf(f, "body:\n  mass: %.17g\n  inertia: {tensor: [", m->mass);
  for (int i = 0; i < 3; i++) {
    fputs(i ? ", " : "", f);
    vec(f, m->inertia[i], 3);
  }
  fprintf(f, "]}\n  cg: ");
  vec(f, m->cg, 3);
  if (m->has_body_size) {
    fprintf(f, "\n  size: ");
    vec(f, m->body_size, 3);
  }
  if (m->has_crank) {
    fprintf(f, "\n  crank_axis: ");
    vec(f, m->crank, 3);
  }
  fputc('\n', f);
  if (d && d->n_part)
    write_catalog(f, d);
  fprintf(f, "isolators:\n");
  for (size_t i = 0; i < m->n_iso; i++) {
    const iso_mount *mt = &m->iso[i];
    const iso_part *part = part_of(d, m, i);
    unsigned pf = part ? part->fields : 0;
    fprintf(f, "  - {name: ");
    quote(f, mt->name);
    fprintf(f, ", position: ");
    vec(f, mt->pos, 3);
    if (part) {
      fprintf(f, ", part: ");
      quote(f, part->name);
    }
    if (!(pf & ISO_PART_STIFFNESS)) {
      fprintf(f, ", stiffness: ");
      vec(f, mt->k, 3);
    }
    write_orientation(f, mt);
    write_mount_model(f, mt, pf);
    if (mt->rated_load > 0 && !(pf & ISO_PART_RATED_LOAD))
      fprintf(f, ", rated_load: %.17g", mt->rated_load);
    if (mt->sway_space > 0 && !(pf & ISO_PART_SWAY_SPACE))
      fprintf(f, ", sway_space: %.17g", mt->sway_space);
    fprintf(f, "}\n");
  }
  if (m->has_damping) {
    fprintf(f, "damping:\n  ratios: ");
    vec(f, m->zeta, 6);
    fputc('\n', f);
  }
  if (d)
    write_design(f, d, x, m);
  return ferror(f) ? ISO_EIO : ISO_OK;
}

/* ---- environments ------------------------------------------------------- */

/* duration_s as a duration_ms that reads back (ms / 1000) to the same
 * double, when one exists among the neighbours of s * 1000. */
static int duration_ms_of(double s, double *ms)
{
  double m0 = s * 1000.0, up = m0, down = m0;
  if (m0 / 1000.0 == s) {
    *ms = m0;
    return 1;
  }
  for (int i = 0; i < 4; i++) {
    up = nextafter(up, INFINITY);
    down = nextafter(down, 0.0);
    if (up / 1000.0 == s) {
      *ms = up;
      return 1;
    }
    if (down > 0 && down / 1000.0 == s) {
      *ms = down;
      return 1;
    }
  }
  return 0;
}

static void write_pairs(FILE *f, const char *key, const double *x, const double *y, size_t n)
{
  fprintf(f, "    %s:\n", key);
  for (size_t i = 0; i < n; i++)
    fprintf(f, "      - [%.17g, %.17g]\n", x[i], y[i]);
}

/* v in the shortest of %.15g, %.16g, %.17g that reads back to v; the
 * length.  out[32]. */
static int shortest(char *out, double v)
{
  for (int prec = 15; prec < 17; prec++) {
    int n = snprintf(out, 32, "%.*g", prec, v);
    if (strtod(out, NULL) == v)
      return n;
  }
  return snprintf(out, 32, "%.17g", v);
}

/* DIR/history_<stem>.csv: the samples of e, "time_s,acceleration_g" then
 * one line each.  OUT: name[size].  ISO_ERANGE when the file would pass the
 * reader's size limit. */
static iso_status write_history_csv(iso_outdir *od, const iso_environment *e, char *name,
                                    size_t size)
{
  char stem[ISO_OUTDIR_NAME_MAX + 1];
  iso_status st = iso_outdir_stem(od, e->name, stem, sizeof stem);
  if (st != ISO_OK)
    return st;
  snprintf(name, size, "history_%.180s.csv", stem);
  iso_outfile *of;
  if ((st = iso_outdir_begin(od, name, &of)) != ISO_OK)
    return st;
  FILE *f = iso_outfile_stream(of);
  size_t bytes = (size_t)fprintf(f, "time_s,acceleration_g\n");
  for (size_t i = 0; i < e->n; i++) {
    char a[32], b[32];
    int la = shortest(a, e->t_s[i]), lb = shortest(b, e->value[i]);
    fprintf(f, "%s,%s\n", a, b);
    bytes += (size_t)la + (size_t)lb + 2;
  }
  if (bytes > ISO_PROBLEM_MAX_BYTES) {
    iso_outfile_end(of, 0);
    return ISO_ERANGE;
  }
  return iso_outfile_end(of, 1);
}

/* force, moment and at of a load (static, sine, psd), when it has one. */
static void write_load(FILE *f, const iso_environment *e)
{
  if (!e->has_load)
    return;
  fprintf(f, "    force: [%.17g, %.17g, %.17g]\n", e->force[0], e->force[1], e->force[2]);
  fprintf(f, "    moment: [%.17g, %.17g, %.17g]\n", e->moment[0], e->moment[1], e->moment[2]);
  if (e->has_at)
    fprintf(f, "    at: [%.17g, %.17g, %.17g]\n", e->at[0], e->at[1], e->at[2]);
}

static void write_env(FILE *f, const iso_environment *e, const char *history_file)
{
  fputs("  - name: ", f);
  quote(f, e->name);
  fprintf(f, "\n    kind: %s\n", iso_env_kind_name(e->kind));
  if (e->kind != ISO_ENV_STATIC && e->input == ISO_INPUT_BASE && e->axis >= 0 && e->axis < 3)
    fprintf(f, "    axis: %c\n", "xyz"[e->axis]);
  write_load(f, e);
  double ms;
  switch (e->kind) {
  case ISO_ENV_PSD:
    write_pairs(f, "psd", e->f_hz, e->value, e->n);
    break;
  case ISO_ENV_HALF_SINE:
    fprintf(f, "    peak_g: %.17g\n", e->peak_g);
    if (duration_ms_of(e->duration_s, &ms))
      fprintf(f, "    duration_ms: %.17g\n", ms);
    else
      fprintf(f, "    duration_s: %.17g\n", e->duration_s);
    break;
  case ISO_ENV_TIME_HISTORY:
    if (history_file) {
      fputs("    file: ", f);
      quote(f, history_file);
      fputc('\n', f);
    } else
      write_pairs(f, "samples", e->t_s, e->value, e->n);
    break;
  case ISO_ENV_SINE:
    if (e->input == ISO_INPUT_BASE)
      fprintf(f, "    amplitude_g: %.17g\n", e->amplitude_g);
    fputs("    frequency_hz: [", f);
    for (size_t i = 0; i < e->n; i++)
      fprintf(f, "%s%.17g", i ? ", " : "", e->f_hz[i]);
    fputs("]\n", f);
    if (e->n == 2 && !e->sweep)
      fputs("    sweep: false\n", f);
    break;
  case ISO_ENV_STATIC:
    if (!e->has_load || e->load_g[0] != 0 || e->load_g[1] != 0 || e->load_g[2] != 0)
      fprintf(f, "    g: [%.17g, %.17g, %.17g]\n", e->load_g[0], e->load_g[1], e->load_g[2]);
    break;
  case ISO_ENV_KIND_COUNT:
    break;
  }
}

iso_status iso_problem_write_environments(FILE *f, const struct iso_problem *p)
{
  size_t n = iso_problem_environment_count(p);
  if (n) {
    fputs("environments:\n", f);
    for (size_t i = 0; i < n; i++)
      write_env(f, iso_problem_environment(p, i), NULL);
  }
  return ferror(f) ? ISO_EIO : ISO_OK;
}

/* The problem's named frames (frames:), for `modes --frame NAME` on the
 * written file; a goal keeps its frame's axes and origin inline. */
static iso_status write_frames(FILE *f, const struct iso_problem *p)
{
  size_t n = iso_problem_frame_count(p);
  if (n)
    fputs("frames:\n", f);
  for (size_t i = 0; i < n; i++) {
    const char *name = iso_problem_frame_name(p, i);
    iso_frame fr;
    iso_status st = iso_problem_find_frame(p, name, &fr);
    if (st != ISO_OK)
      return st;
    fputs("  ", f);
    quote(f, name);
    fputs(": ", f);
    write_frame(f, &fr);
    fputc('\n', f);
  }
  return ISO_OK;
}

iso_status iso_problem_write_file(iso_outdir *od, const char *name, const iso_model *m,
                                  const iso_design *d, const double *x,
                                  const struct iso_problem *p)
{
  if (!od || !name || !m)
    return ISO_EINVAL;
  iso_outfile *of;
  iso_status st = iso_outdir_begin(od, name, &of);
  if (st != ISO_OK)
    return st;
  FILE *f = iso_outfile_stream(of);
  st = iso_problem_write(f, m, d, x);
  if (st == ISO_OK && p)
    st = write_frames(f, p);
  size_t n = p ? iso_problem_environment_count(p) : 0;
  if (st == ISO_OK && n)
    fputs("environments:\n", f);
  for (size_t i = 0; i < n && st == ISO_OK; i++) {
    const iso_environment *e = iso_problem_environment(p, i);
    char file[ISO_OUTDIR_NAME_MAX + 1];
    int beside = e->kind == ISO_ENV_TIME_HISTORY && e->n > INLINE_SAMPLES;
    if (beside)
      st = write_history_csv(od, e, file, sizeof file);
    if (st == ISO_OK)
      write_env(f, e, beside ? file : NULL);
  }
  if (st == ISO_OK && ferror(f))
    st = ISO_EIO;
  iso_status end = iso_outfile_end(of, st == ISO_OK);
  return st != ISO_OK ? st : end;
}
