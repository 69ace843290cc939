/*
 * plot_layout.c - iso_plot_layout (isolayout/report.h): three orthographic
 * views (X-Y, X-Z, Y-Z) of the isolators (dots with their names), the CG
 * (circled cross) and, for every isolator a design variable moves, the box
 * its position can take within the bounds; a key in the fourth quarter of
 * the page.  Drawn with the machinery of plot.c (plot_int.h).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "isolayout/report.h"
#include "isolayout/response.h"
#include "outdir_int.h"
#include "plot_int.h"

/* The CG mark: a circle of radius r mm with a cross, in the current colour. */
static void cg_mark(PLFLT x, PLFLT y, double r)
{
  if (!isfinite(x) || !isfinite(y))
    return;
  double wx, wy;
  iso__world_per_mm(&wx, &wy);
  plwidth(1.8);
  plarc(x, y, r * wx, r * wy, 0.0, 360.0, 0.0, 0);
  iso__line2(x - r * wx, y, x + r * wx, y);
  iso__line2(x, y - r * wy, x, y + r * wy);
  plwidth(1.0);
}

/* ---- layout ------------------------------------------------------------------- */

typedef struct layout_data {
  size_t n;
  double (*pos)[3];
  char (*name)[64];
  iso_span *span;
  int any_driven;
  double cg[3];
  double lo[3], hi[3]; /* plotted range per axis, shared by the views */
  const char *len_unit;
} layout_data;

static void layout_spans(layout_data *L, const iso_design *d)
{
  L->any_driven = iso__position_spans(d, L->n, (const double(*)[3])L->pos, L->span);
}

int iso__position_spans(const iso_design *d, size_t n, const double (*pos)[3], iso_span *span)
{
  int any = 0;
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++) {
      span[i].lo[a] = span[i].hi[a] = pos[i][a];
      span[i].driven[a] = 0;
    }
  if (!d)
    return 0;
  size_t nv = iso_design_variable_count(d);
  for (size_t v = 0; v < nv; v++) {
    const iso_variable *var = iso_design_variable(d, v);
    if (!var || !var->links || !isfinite(var->lo) || !isfinite(var->hi))
      continue;
    for (size_t l = 0; l < var->n_links; l++) {
      const iso_link *k = &var->links[l];
      if (k->isolator >= n || k->field < ISO_FIELD_X || k->field > ISO_FIELD_Z ||
          !isfinite(k->factor))
        continue;
      int a = (int)k->field - (int)ISO_FIELD_X;
      double p = k->factor * var->lo, q = k->factor * var->hi;
      double lo = p < q ? p : q, hi = p < q ? q : p;
      iso_span *s = &span[k->isolator];
      if (!s->driven[a]) {
        s->lo[a] = lo;
        s->hi[a] = hi;
        s->driven[a] = 1;
      } else { /* a field driven twice: not from a valid file; take the union */
        s->lo[a] = lo < s->lo[a] ? lo : s->lo[a];
        s->hi[a] = hi > s->hi[a] ? hi : s->hi[a];
      }
      any = 1;
    }
  }
  return any;
}

/* The plotted range of each axis: everything drawn, padded by a share of
 * the largest extent so that no view is empty, flat or cramped. */
static void layout_ranges(layout_data *L)
{
  double lo[3], hi[3];
  for (int a = 0; a < 3; a++) {
    lo[a] = isfinite(L->cg[a]) ? L->cg[a] : 0.0;
    hi[a] = lo[a];
    for (size_t i = 0; i < L->n; i++) {
      double p = L->span[i].lo[a], q = L->span[i].hi[a];
      if (isfinite(p) && p < lo[a])
        lo[a] = p;
      if (isfinite(q) && q > hi[a])
        hi[a] = q;
    }
  }
  double size = 0.0;
  for (int a = 0; a < 3; a++)
    if (hi[a] - lo[a] > size)
      size = hi[a] - lo[a];
  if (!(size > 0.0) || !isfinite(size)) { /* one point: a unit around it */
    double m = 0.0;
    for (int a = 0; a < 3; a++)
      m = fabs(lo[a]) > m ? fabs(lo[a]) : m;
    size = m > 0.0 && isfinite(m) ? 0.5 * m : 1.0;
  }
  for (int a = 0; a < 3; a++) {
    double c = 0.5 * (lo[a] + hi[a]);
    double half = 0.5 * (hi[a] - lo[a]) + 0.12 * size;
    if (half < 0.3 * size)
      half = 0.3 * size;
    L->lo[a] = c - half;
    L->hi[a] = c + half;
  }
}

/* The ranges of the isolators that move in the view of axes a, b: a
 * rectangle, or a segment when one moves along one of them only. */
static void view_ranges(const layout_data *L, int a, int b)
{
  for (size_t i = 0; i < L->n; i++) {
    const iso_span *s = &L->span[i];
    if (!s->driven[a] && !s->driven[b])
      continue;
    PLFLT x0 = s->lo[a], x1 = s->hi[a], y0 = s->lo[b], y1 = s->hi[b];
    if (x1 > x0 && y1 > y0) {
      PLFLT px[4] = {x0, x1, x1, x0}, py[4] = {y0, y0, y1, y1};
      plcol0(C_RANGE);
      plfill(4, px, py);
      PLFLT ox[5] = {x0, x1, x1, x0, x0}, oy[5] = {y0, y0, y1, y1, y0};
      plcol0(C_RANGE_EDGE);
      plwidth(1.0);
      plline(5, ox, oy);
    } else { /* moves along one axis of this view only: a segment */
      plcol0(C_RANGE_EDGE);
      plwidth(3.0);
      iso__line2(x0, y0, x1, y1);
      plwidth(1.0);
    }
  }
}

/* The isolators' names above their dots in the view of axes a, b (ranges
 * xr, yr): those that coincide in this view share one label. */
static void view_names(const layout_data *L, int a, int b, double xr, double yr)
{
  double wx, wy;
  iso__world_per_mm(&wx, &wy);
  const double tol = 1e-9 * (xr > yr ? xr : yr);
  plschr(0.0, 0.65);
  for (size_t i = 0; i < L->n; i++) {
    PLFLT x = L->pos[i][a], y = L->pos[i][b];
    int first = isfinite(x) && isfinite(y);
    for (size_t j = 0; j < i && first; j++)
      if (fabs(L->pos[j][a] - x) <= tol && fabs(L->pos[j][b] - y) <= tol)
        first = 0;
    if (!first)
      continue;
    char label[200];
    size_t used = 0;
    label[0] = '\0';
    for (size_t j = i; j < L->n; j++) {
      if (!(fabs(L->pos[j][a] - x) <= tol && fabs(L->pos[j][b] - y) <= tol))
        continue;
      size_t need = strlen(L->name[j]) + (used ? 2 : 0);
      if (used + need + 7 >= sizeof label) { /* room for ", ..." and the NUL */
        memcpy(label + used, ", \xe2\x80\xa6", 6); /* ", ..." (ellipsis) */
        used += 5;
        break;
      }
      used += (size_t)snprintf(label + used, sizeof label - used, "%s%s", used ? ", " : "",
                               L->name[j]);
    }
    plcol0(C_BLACK);
    /* just above the dot: centred, or flush toward the inside near an edge */
    double u = (x - L->lo[a]) / xr;
    iso__text_at(x, y + 4.2 * wy, u < 0.25 ? 0.2 : u > 0.75 ? 0.8 : 0.5, label);
  }
  plschr(0.0, 0.8);
}

/* One view: axis a across, axis b up. */
static void layout_view(const layout_data *L, int a, int b, PLFLT vx0, PLFLT vx1, PLFLT vy0,
                        PLFLT vy1)
{
  static const char *const axis_name[3] = {"X", "Y", "Z"};
  double xr = L->hi[a] - L->lo[a], yr = L->hi[b] - L->lo[b];
  plvpas(vx0, vx1, vy0, vy1, yr / xr);
  plwind(L->lo[a], L->hi[a], L->lo[b], L->hi[b]);

  /* ranges first, so markers and names sit on top */
  view_ranges(L, a, b);

  char xl[64], yl[64];
  snprintf(xl, sizeof xl, "%s (%s)", axis_name[a], L->len_unit);
  snprintf(yl, sizeof yl, "%s (%s)", axis_name[b], L->len_unit);
  iso__axes("bcnst", "bcnstv");
  iso__mtext("b", 3.0, 0.5, 0.5, xl);
  iso__mtext("l", 3.5, 0.5, 0.5, yl);
  char title[32];
  snprintf(title, sizeof title, "%s-%s view", axis_name[a], axis_name[b]);
  iso__mtext("t", 1.0, 0.5, 0.5, title);

  /* CG, isolators, then their names */
  plcol0(C_RED);
  cg_mark(L->cg[a], L->cg[b], 3.0);
  plcol0(C_BLUE);
  for (size_t i = 0; i < L->n; i++)
    iso__disc(L->pos[i][a], L->pos[i][b], 1.4);
  view_names(L, a, b, xr, yr);
}

/* The fourth quarter: what the marks mean, units, the CG. */
static void layout_key(const layout_data *L, PLFLT vx0, PLFLT vx1, PLFLT vy0, PLFLT vy1)
{
  plvpor(vx0, vx1, vy0, vy1);
  plwind(0.0, 1.0, 0.0, 1.0);
  char buf[160];
  PLFLT x = 0.08, y = 0.85;
  plcol0(C_BLUE);
  iso__disc(x, y, 1.4);
  plcol0(C_BLACK);
  plptex(0.16, y, 1.0, 0.0, 0.0, "isolator, its name above");
  y = 0.72;
  plcol0(C_RED);
  cg_mark(x, y, 3.0);
  plcol0(C_BLACK);
  plptex(0.16, y, 1.0, 0.0, 0.0, "CG");
  if (L->any_driven) {
    PLFLT bx[4] = {0.04, 0.12, 0.12, 0.04}, by[4] = {0.555, 0.555, 0.625, 0.625};
    plcol0(C_RANGE);
    plfill(4, bx, by);
    PLFLT ox[5] = {0.04, 0.12, 0.12, 0.04, 0.04}, oy[5] = {0.555, 0.555, 0.625, 0.625, 0.555};
    plcol0(C_RANGE_EDGE);
    plline(5, ox, oy);
    plcol0(C_BLACK);
    plptex(0.16, 0.59, 1.0, 0.0, 0.0, "range the variables allow");
  } else {
    plcol0(C_BLACK);
    plptex(0.16, 0.59, 1.0, 0.0, 0.0, "(no position is a variable)");
  }
  snprintf(buf, sizeof buf, "%zu isolator%s, model frame, %s", L->n, L->n == 1 ? "" : "s",
           L->len_unit);
  iso__text_at(0.04, 0.42, 0.0, buf);
  snprintf(buf, sizeof buf, "CG at (%.4g, %.4g, %.4g)", L->cg[0], L->cg[1], L->cg[2]);
  iso__text_at(0.04, 0.31, 0.0, buf);
}

static iso_status layout_draw(const char *path, const iso_model *m, const iso_design *d)
{
  if (!path || !*path || !m)
    return ISO_EINVAL;
  layout_data L;
  memset(&L, 0, sizeof L);
  L.n = iso_model_isolator_count(m);
  size_t cells = L.n ? L.n : 1;
  L.pos = calloc(cells, sizeof *L.pos);
  L.name = calloc(cells, sizeof *L.name);
  L.span = calloc(cells, sizeof *L.span);
  iso_status st = ISO_ENOMEM;
  if (!L.pos || !L.name || !L.span)
    goto done;
  for (size_t i = 0; i < L.n; i++) {
    iso_isolator iso;
    if (iso_model_get_isolator(m, i, &iso) != ISO_OK) {
      st = ISO_EINVAL;
      goto done;
    }
    memcpy(L.pos[i], iso.position, sizeof L.pos[i]);
    snprintf(L.name[i], sizeof L.name[i], "%s", iso.name ? iso.name : "?");
  }
  iso_model_get_cg(m, L.cg);
  L.len_unit = iso_units_length(iso_model_units(m));
  layout_spans(&L, d);
  layout_ranges(&L);

  iso_picture pic;
  if ((st = iso__pic_begin(&pic, 1000, 860)) != ISO_OK)
    goto done;
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(C_BLACK);
  plschr(0.0, 1.1);
  char title[160];
  const char *name = iso_model_name(m);
  snprintf(title, sizeof title, "Isolator layout%s%s", name && *name ? ": " : "",
           name ? name : "");
  iso__text_at(0.5, 0.962, 0.5, title);
  plschr(0.0, 0.8);
  layout_view(&L, 0, 1, 0.08, 0.48, 0.56, 0.90); /* X-Y */
  layout_view(&L, 0, 2, 0.58, 0.98, 0.56, 0.90); /* X-Z */
  layout_view(&L, 1, 2, 0.08, 0.48, 0.09, 0.43); /* Y-Z */
  layout_key(&L, 0.58, 0.98, 0.09, 0.43);
  st = iso__pic_end(&pic, path);
done:
  free(L.pos);
  free(L.name);
  free(L.span);
  return st;
}

typedef struct layout_args {
  const iso_model *m;
  const iso_design *d;
} layout_args;

static iso_status layout_thunk(const char *path, const void *args)
{
  const layout_args *a = args;
  return layout_draw(path, a->m, a->d);
}

iso_status iso_plot_layout(const char *path, const iso_model *m, const iso_design *d)
{
  layout_args a = {m, d};
  return iso__pic_isolated(path, layout_thunk, &a);
}
