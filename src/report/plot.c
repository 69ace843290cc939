/*
 * plot.c - the pictures of a layout, drawn with PLplot's "svg" device.
 *
 *   iso_plot_layout            three orthographic views (X-Y, X-Z, Y-Z) of
 *                              the isolators (dots with their names), the
 *                              CG (circled cross) and, for every isolator a
 *                              design variable moves, the box its position
 *                              can take within the bounds; a key in the
 *                              fourth quarter of the page.
 *   iso_plot_convergence       objective of every evaluation (thin line)
 *                              and the best so far (thick line), log y.
 *   iso_plot_transmissibility  |T| of the CG translations (G/G, top) and
 *                              rotations (bottom) against frequency,
 *                              log-log, with band goals shaded and the
 *                              natural frequencies as dashed lines.
 *
 * Every picture uses a stream of its own (plmkstrm ... plend1) that renders
 * into memory (open_memstream handed over with plsfile, so PLplot never
 * opens a file, never prompts and cannot fail half-way through a file of
 * ours).  The bytes are then written through iso__file_replace() (a fresh
 * temporary name beside PATH, renamed onto it: outdir.c).
 * PLplot's recoverable errors (plabort) are caught by a handler that marks
 * the picture failed instead of printing.  The svg device writes no dates
 * or random ids, so the same input gives the same bytes.
 *
 * That machinery and the small drawing helpers are shared (plot_int.h)
 * with the files that draw pictures of their own (plot_env.c).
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

/* ---- palette -------------------------------------------------------------- */

static void set_palette(void)
{
  static const struct {
    PLINT r, g, b;
    PLFLT a;
  } pal[C_COUNT] = {
      [C_WHITE] = {255, 255, 255, 1.0},  [C_BLACK] = {0, 0, 0, 1.0},
      [C_GRID] = {215, 215, 215, 1.0},   [C_RED] = {200, 30, 30, 1.0},
      [C_GREEN] = {20, 140, 40, 1.0},    [C_BLUE] = {30, 70, 210, 1.0},
      [C_BAND] = {90, 190, 90, 0.22},    [C_RANGE] = {255, 160, 0, 0.22},
      [C_RANGE_EDGE] = {215, 120, 0, 1.0}, [C_MODE] = {110, 110, 110, 1.0},
      [C_HISTORY] = {120, 150, 220, 1.0}, [C_BAR] = {70, 120, 200, 1.0},
      [C_BAR_OVER] = {210, 50, 40, 1.0},  [C_BAR_OTHER] = {150, 150, 150, 1.0},
  };
  plscmap0n(16);
  for (int i = 0; i < C_COUNT; i++)
    plscol0a(i, pal[i].r, pal[i].g, pal[i].b, pal[i].a);
}

/* ---- one picture: stream, memory buffer, file ------------------------------ */

/* On a log axis a value at or below the floor (zero, negative) counts as
 * zero: objectives below 1e-16, and |T| below 1e-12 (round-off of exact
 * zeros, e.g. of an unrestrained DOF, is around 1e-16 of the input). */
#define CONV_FLOOR 1e-16
#define TR_FLOOR 1e-12

/* Set by on_abort() when PLplot rejected a call (it would print otherwise). */
static int pl_failed;

static void on_abort(PLCHAR_VECTOR msg)
{
  (void)msg;
  pl_failed = 1;
}

/* Is the "svg" device there?  Asking first keeps PLplot from falling back
 * to a device whose name merely starts with "svg", or from prompting on
 * stdin for one. */
static int svg_available(void)
{
  PLCHAR_VECTOR menu_list[128], name_list[128];
  PLCHAR_VECTOR *menu = menu_list, *names = name_list;
  int n = 128;
  plgDevs(&menu, &names, &n);
  for (int i = 0; i < n && i < 128; i++)
    if (names[i] && strcmp(names[i], "svg") == 0)
      return 1;
  return 0;
}

/* Opens a w x h point page on a fresh stream.  On ISO_OK the caller draws
 * and then calls iso__pic_end(), which tears everything down. */
iso_status iso__pic_begin(iso_picture *p, PLINT w, PLINT h)
{
  memset(p, 0, sizeof *p);
  if (!svg_available())
    return ISO_EIO;
  p->mem = open_memstream(&p->buf, &p->len);
  if (!p->mem)
    return ISO_ENOMEM;
  plgstrm(&p->prev_stream);
  PLINT s = -1;
  plmkstrm(&s);
  if (s < 0) { /* no free stream; plmkstrm did not switch */
    fclose(p->mem);
    free(p->buf);
    return ISO_EIO;
  }
  pl_failed = 0;
  plsabort(on_abort);
  plsdev("svg");
  plsetopt("drvopt", "text_clipping=0"); /* labels near an edge stay whole */
  plsfile(p->mem);
  plspage(0.0, 0.0, w, h, 0, 0);
  plspause(0);
  set_palette();
  plinit();
  pladv(0);
  plschr(0.0, 0.8);
  return ISO_OK;
}

/* Ends the stream (which closes p->mem) and, when everything went well,
 * writes the picture to path. */
iso_status iso__pic_end(iso_picture *p, const char *path)
{
  plend1();
  plsstrm(p->prev_stream);
  plsabort(NULL);
  static const char tail[] = "</svg>\n";
  iso_status st = ISO_EIO;
  if (!pl_failed && p->buf && p->len >= sizeof tail - 1 &&
      memcmp(p->buf + p->len - (sizeof tail - 1), tail, sizeof tail - 1) == 0)
    st = iso__file_replace(path, p->buf, p->len);
  free(p->buf);
  p->buf = NULL;
  return st;
}

/* ---- small drawing helpers ---------------------------------------------------- */

/* Copies text for PLplot: '#' (PLplot's escape) doubled, control bytes and
 * invalid UTF-8 replaced by '?', cut (at a character boundary) to fit. */
void iso__pl_escape(char *out, size_t cap, const char *in)
{
  size_t j = 0;
  const unsigned char *s = (const unsigned char *)(in ? in : "");
  while (*s) {
    unsigned char c = *s;
    size_t len = 1;
    int valid = 1;
    if (c >= 0x80) {
      len = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
      if (len == 0) {
        valid = 0;
        len = 1;
      } else {
        for (size_t k = 1; k < len; k++)
          if ((s[k] & 0xC0) != 0x80) {
            valid = 0;
            break;
          }
        if (valid && ((c == 0xE0 && s[1] < 0xA0) || (c == 0xED && s[1] >= 0xA0) ||
                      (c == 0xF0 && s[1] < 0x90) || (c == 0xF4 && s[1] >= 0x90)))
          valid = 0;
        if (!valid)
          len = 1;
      }
    }
    const char *src = (const char *)s;
    size_t add = len;
    if (!valid || c < 0x20 || c == 0x7F) {
      src = "?";
      add = 1;
    } else if (c == '#') {
      src = "##";
      add = 2;
    }
    if (j + add >= cap)
      break;
    memcpy(out + j, src, add);
    j += add;
    s += len;
  }
  out[j] = '\0';
}

/* plptex with escaped text; nothing for an empty string (the svg device
 * prints a complaint to stdout for those). */
void iso__text_at(PLFLT x, PLFLT y, PLFLT just, const char *raw)
{
  char t[256];
  iso__pl_escape(t, sizeof t, raw);
  if (t[0])
    plptex(x, y, 1.0, 0.0, just, t);
}

/* Same for plmtex, whose text is ours (already in PLplot syntax). */
void iso__mtext(const char *side, PLFLT disp, PLFLT pos, PLFLT just, const char *text)
{
  if (text && text[0])
    plmtex(side, disp, pos, just, text);
}

void iso__line2(PLFLT x0, PLFLT y0, PLFLT x1, PLFLT y1)
{
  PLFLT x[2] = {x0, x1}, y[2] = {y0, y1};
  plline(2, x, y);
}

/* Light grid, then the box and labels in black. */
void iso__axes(const char *xopt, const char *yopt)
{
  char xg[16], yg[16];
  snprintf(xg, sizeof xg, "g%s", strchr(xopt, 'l') ? "l" : "");
  snprintf(yg, sizeof yg, "g%s", strchr(yopt, 'l') ? "l" : "");
  plcol0(C_GRID);
  plwidth(0.5);
  plbox(xg, 0.0, 0, yg, 0.0, 0);
  plcol0(C_BLACK);
  plwidth(1.0);
  plbox(xopt, 0.0, 0, yopt, 0.0, 0);
}

/* log10 of a value for a log axis: -INFINITY for "zero" (<= floor), NAN
 * if not finite. */
double iso__log_value(double v, double floor_value)
{
  if (!isfinite(v))
    return NAN;
  return v > floor_value ? log10(v) : -INFINITY;
}

/* Decade-aligned [lo, hi] (log10) for the finite entries of v[n] within
 * max_decades of the largest (the rest is clipped; a curve that is all far
 * below the others does not stretch the axis).  [-1, 1] when there is none. */
void iso__log_range(const double *v, size_t n, double max_decades, double *lo, double *hi)
{
  double a = INFINITY, b = -INFINITY;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i]) && v[i] > b)
      b = v[i];
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i]) && v[i] >= b - max_decades && v[i] < a)
      a = v[i];
  if (!(a <= b)) {
    *lo = -1.0;
    *hi = 1.0;
    return;
  }
  *lo = floor(a + 1e-9);
  *hi = ceil(b - 1e-9);
  if (*hi <= *lo) {
    *lo -= 1.0;
    *hi += 1.0;
  }
}

/* Draws (x[i], y[i]) as one line through its finite points (NAN and
 * +-INFINITY are skipped, or -INFINITY, "zero", drawn at zero_y when that
 * is finite).  Reorders x and y in place. */
void iso__line_log(size_t n, PLFLT *x, PLFLT *y, double zero_y)
{
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    double yi = y[i] == -INFINITY ? zero_y : y[i];
    if (isfinite(x[i]) && isfinite(yi)) {
      x[k] = x[i];
      y[k] = yi;
      k++;
    }
  }
  if (k >= 2)
    plline((PLINT)k, x, y);
  else if (k == 1) /* a lone point: a short tick so that it shows */
    plptex(x[0], y[0], 1.0, 0.0, 0.5, "+");
}

/* World units per mm in the current viewport, along x and y. */
static void world_per_mm(double *wx, double *wy)
{
  PLFLT w0, w1, w2, w3, v0, v1, v2, v3, s0, s1, s2, s3;
  plgvpw(&w0, &w1, &w2, &w3);
  plgvpd(&v0, &v1, &v2, &v3);
  plgspa(&s0, &s1, &s2, &s3);
  double mx = (v1 - v0) * (s1 - s0), my = (v3 - v2) * (s3 - s2);
  *wx = mx > 0.0 ? (w1 - w0) / mx : 0.0;
  *wy = my > 0.0 ? (w3 - w2) / my : 0.0;
}

/* A filled disc of radius r mm, in the current colour (drawn as a polygon:
 * plpoin's symbols are font glyphs on this device); an isolator. */
void iso__disc(PLFLT x, PLFLT y, double r)
{
  if (!isfinite(x) || !isfinite(y))
    return;
  double wx, wy;
  world_per_mm(&wx, &wy);
  plarc(x, y, r * wx, r * wy, 0.0, 360.0, 0.0, 1);
}

/* The CG mark: a circle of radius r mm with a cross, in the current colour. */
static void cg_mark(PLFLT x, PLFLT y, double r)
{
  if (!isfinite(x) || !isfinite(y))
    return;
  double wx, wy;
  world_per_mm(&wx, &wy);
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

/* One view: axis a across, axis b up. */
static void layout_view(const layout_data *L, int a, int b, PLFLT vx0, PLFLT vx1, PLFLT vy0,
                        PLFLT vy1)
{
  static const char *const axis_name[3] = {"X", "Y", "Z"};
  double xr = L->hi[a] - L->lo[a], yr = L->hi[b] - L->lo[b];
  plvpas(vx0, vx1, vy0, vy1, yr / xr);
  plwind(L->lo[a], L->hi[a], L->lo[b], L->hi[b]);

  /* ranges first, so markers and names sit on top */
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

  char xl[64], yl[64];
  snprintf(xl, sizeof xl, "%s (%s)", axis_name[a], L->len_unit);
  snprintf(yl, sizeof yl, "%s (%s)", axis_name[b], L->len_unit);
  iso__axes("bcnst", "bcnstv");
  iso__mtext("b", 3.0, 0.5, 0.5, xl);
  iso__mtext("l", 3.5, 0.5, 0.5, yl);
  char title[32];
  snprintf(title, sizeof title, "%s-%s view", axis_name[a], axis_name[b]);
  iso__mtext("t", 1.0, 0.5, 0.5, title);

  /* CG, isolators, then their names (those that coincide in this view
   * share one label) */
  plcol0(C_RED);
  cg_mark(L->cg[a], L->cg[b], 3.0);
  plcol0(C_BLUE);
  for (size_t i = 0; i < L->n; i++)
    iso__disc(L->pos[i][a], L->pos[i][b], 1.4);
  double wx, wy;
  world_per_mm(&wx, &wy);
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

iso_status iso_plot_layout(const char *path, const iso_model *m, const iso_design *d)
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

/* ---- convergence -------------------------------------------------------------- */

/* Keeps at most this many points per curve (min and max of each bucket). */
#define CONV_MAX_POINTS 4000

/* Fills x[], y[] (log10) with the curve v[n], thinned to CONV_MAX_POINTS by
 * keeping the extremes of each bucket in order.  Returns the count. */
static size_t conv_points(const double *v, size_t n, PLFLT *x, PLFLT *y)
{
  if (n <= CONV_MAX_POINTS) {
    for (size_t i = 0; i < n; i++) {
      x[i] = (PLFLT)(i + 1);
      y[i] = iso__log_value(v[i], CONV_FLOOR);
    }
    return n;
  }
  size_t buckets = CONV_MAX_POINTS / 2, k = 0;
  for (size_t b = 0; b < buckets; b++) {
    size_t i0 = (size_t)((double)b * (double)n / (double)buckets);
    size_t i1 = (size_t)((double)(b + 1) * (double)n / (double)buckets);
    if (i1 > n)
      i1 = n;
    size_t imin = n, imax = n;
    for (size_t i = i0; i < i1; i++) {
      double lv = iso__log_value(v[i], CONV_FLOOR);
      if (isnan(lv)) /* -INFINITY (zero) is a value, the lowest */
        continue;
      if (imin == n || lv < iso__log_value(v[imin], CONV_FLOOR))
        imin = i;
      if (imax == n || lv > iso__log_value(v[imax], CONV_FLOOR))
        imax = i;
    }
    if (imin == n)
      continue;
    size_t first = imin < imax ? imin : imax, second = imin < imax ? imax : imin;
    x[k] = (PLFLT)(first + 1);
    y[k++] = iso__log_value(v[first], CONV_FLOOR);
    if (second != first) {
      x[k] = (PLFLT)(second + 1);
      y[k++] = iso__log_value(v[second], CONV_FLOOR);
    }
  }
  return k;
}

static void conv_panel(const double *history, const double *best, size_t n)
{
  plvpor(0.10, 0.95, 0.12, 0.88);
  size_t cap = n < CONV_MAX_POINTS ? n : CONV_MAX_POINTS;
  PLFLT *hx = NULL, *hy = NULL, *bx = NULL, *by = NULL;
  size_t nh = 0, nb = 0;
  if (n > 0) {
    hx = malloc(cap * sizeof *hx);
    hy = malloc(cap * sizeof *hy);
    bx = malloc(cap * sizeof *bx);
    by = malloc(cap * sizeof *by);
    if (!hx || !hy || !bx || !by) {
      pl_failed = 1;
      goto out;
    }
    nh = conv_points(history, n, hx, hy);
    nb = conv_points(best, n, bx, by);
  }

  double ylo = -1.0, yhi = 1.0;
  if (nh + nb > 0) {
    double *all = malloc((nh + nb) * sizeof *all);
    if (!all) {
      pl_failed = 1;
      goto out;
    }
    memcpy(all, hy, nh * sizeof *all);
    memcpy(all + nh, by, nb * sizeof *all);
    iso__log_range(all, nh + nb, 16.0, &ylo, &yhi);
    free(all);
  }
  double xlo = 1.0, xhi = n > 1 ? (double)n : 2.0;
  if (n <= 1)
    xlo = 0.0;
  plwind(xlo, xhi, ylo, yhi);
  plsxax(7, 0); /* evaluation numbers in full, not "(x10^5)" */
  iso__axes("bcnst", "bclnstv");
  iso__mtext("b", 3.0, 0.5, 0.5, "evaluation");
  iso__mtext("l", 4.0, 0.5, 0.5, "objective");
  char title[96];
  snprintf(title, sizeof title, "Convergence: %zu evaluation%s", n, n == 1 ? "" : "s");
  plschr(0.0, 1.0);
  iso__mtext("t", 1.5, 0.5, 0.5, title);
  plschr(0.0, 0.8);
  if (n == 0) {
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5, "no evaluations");
    goto out;
  }

  int zeros = 0, values = 0; /* values <= 0 go on the bottom axis */
  for (size_t i = 0; i < nh; i++) {
    zeros |= hy[i] == -INFINITY;
    values |= !isnan(hy[i]);
  }
  for (size_t i = 0; i < nb; i++) {
    zeros |= by[i] == -INFINITY;
    values |= !isnan(by[i]);
  }
  if (!values) {
    plcol0(C_BLACK);
    plptex(0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5, "no finite objective values");
  }
  if (zeros) {
    plschr(0.0, 0.6);
    plcol0(C_BLACK);
    iso__mtext("b", 4.5, 0.0, 0.0, "values <= 0 are drawn on the bottom axis");
    plschr(0.0, 0.8);
  }
  plcol0(C_HISTORY);
  plwidth(0.8);
  iso__line_log(nh, hx, hy, ylo);
  plcol0(C_RED);
  plwidth(2.5);
  iso__line_log(nb, bx, by, ylo);
  plwidth(1.0);

  PLINT opt[2] = {PL_LEGEND_LINE, PL_LEGEND_LINE};
  PLINT tcol[2] = {C_BLACK, C_BLACK}, lcol[2] = {C_HISTORY, C_RED}, lsty[2] = {1, 1};
  PLFLT lw[2] = {0.8, 2.5};
  PLCHAR_VECTOR text[2] = {"objective per evaluation", "best so far"};
  PLFLT lgw, lgh;
  pllegend(&lgw, &lgh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_VIEWPORT | PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT,
           0.02, 0.03, 0.08, C_WHITE, C_BLACK, 1, 0, 0, 2, opt, 1.0, 0.8, 2.0, 0.0, tcol, text,
           NULL, NULL, NULL, NULL, lcol, lsty, lw, NULL, NULL, NULL, NULL);
out:
  free(hx);
  free(hy);
  free(bx);
  free(by);
}

iso_status iso_plot_convergence(const char *path, const double *history, const double *best,
                                size_t n)
{
  if (!path || !*path || (n > 0 && !history))
    return ISO_EINVAL;
  double *own = NULL;
  if (n > 0 && !best) { /* derive the best so far */
    own = malloc(n * sizeof *own);
    if (!own)
      return ISO_ENOMEM;
    double b = NAN;
    for (size_t i = 0; i < n; i++) {
      if (isfinite(history[i]) && !(history[i] >= b))
        b = history[i];
      own[i] = b;
    }
    best = own;
  }
  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, 600);
  if (st == ISO_OK) {
    conv_panel(history, best, n);
    st = iso__pic_end(&pic, path);
  }
  free(own);
  return st;
}

/* ---- transmissibility --------------------------------------------------------- */

#define TR_POINTS 400

typedef struct tr_data {
  PLFLT lf[TR_POINTS];       /* log10 f */
  double lt[6][TR_POINTS];   /* log10 |T| per DOF, NAN where not finite */
  double flo, fhi;           /* requested range, Hz */
  double wlo, whi;           /* the same in log10 Hz: the plot window */
  const iso_modes *modes;
  const iso_design *d;
  int n_bands;
} tr_data;

static int tr_band(const tr_data *T, size_t i, double *lo, double *hi)
{
  const iso_goal *g = iso_design_goal(T->d, i);
  if (!g || g->kind != ISO_GOAL_BAND)
    return 0;
  *lo = g->min_hz > T->flo ? g->min_hz : T->flo;
  *hi = g->max_hz < T->fhi ? g->max_hz : T->fhi;
  return isfinite(*lo) && isfinite(*hi) && *lo > 0.0 && *lo < *hi;
}

/* Labels for a log frequency axis [wlo, whi] (log10 Hz) holding fewer
 * than two powers of ten, where PLplot writes one label or none: at the
 * 1, 2, 5 multiples inside when there are two or more, else at every
 * multiple 1..9 inside and, when that makes fewer than two, at the ends. */
static void freq_label(double lv, double wlo, double whi)
{
  char t[32];
  snprintf(t, sizeof t, "%.3g", pow(10.0, lv));
  plmtex("b", 1.6, (lv - wlo) / (whi - wlo), 0.5, t);
}

void iso__freq_labels(double wlo, double whi)
{
  double inside[2][24]; /* [0]: 1, 2, 5 multiples; [1]: all */
  int n[2] = {0, 0};
  for (double k = floor(wlo); k <= floor(whi) + 0.5; k += 1.0)
    for (int m = 1; m <= 9; m++) {
      double lv = k + log10((double)m);
      if (lv < wlo - 1e-9 || lv > whi + 1e-9)
        continue;
      if (n[0] < 24 && (m == 1 || m == 2 || m == 5))
        inside[0][n[0]++] = lv;
      if (n[1] < 24)
        inside[1][n[1]++] = lv;
    }
  int use = n[0] >= 2 ? 0 : 1;
  for (int i = 0; i < n[use]; i++)
    freq_label(inside[use][i], wlo, whi);
  if (n[use] >= 2)
    return;
  double gap = 0.15 * (whi - wlo);
  if (n[use] == 0 || inside[use][0] - wlo > gap)
    freq_label(wlo, wlo, whi);
  if (n[use] == 0 || whi - inside[use][0] > gap)
    freq_label(whi, wlo, whi);
}

/* One panel: DOFs first..first+2 of T. */
static void tr_panel(const tr_data *T, int first, PLFLT vy0, PLFLT vy1, const char *ylabel,
                     const char *title)
{
  static const PLINT colour[3] = {C_RED, C_GREEN, C_BLUE};
  double ylo, yhi;
  iso__log_range(T->lt[first], 3 * TR_POINTS, 7.0, &ylo, &yhi);
  plvpor(0.11, 0.79, vy0, vy1);
  plwind(T->wlo, T->whi, ylo, yhi);

  /* band goals, behind everything */
  size_t ng = T->d ? iso_design_goal_count(T->d) : 0;
  plcol0(C_BAND);
  for (size_t i = 0; i < ng; i++) {
    double lo, hi;
    if (!tr_band(T, i, &lo, &hi))
      continue;
    PLFLT x0 = log10(lo), x1 = log10(hi);
    PLFLT px[4] = {x0, x1, x1, x0}, py[4] = {ylo, ylo, yhi, yhi};
    plfill(4, px, py);
  }
  int decades = floor(T->whi + 1e-9) - ceil(T->wlo - 1e-9) >= 1.0; /* two or more */
  iso__axes(decades ? "bclnst" : "bclst", "bclnstv");
  if (!decades)
    iso__freq_labels(T->wlo, T->whi);
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
  iso__mtext("t", 0.8, 0.5, 0.5, title);

  /* natural frequencies */
  plcol0(C_MODE);
  pllsty(2);
  plschr(0.0, 0.6);
  for (int j = 0; j < 6; j++) {
    double f = T->modes->freq_hz[j];
    if (!(isfinite(f) && f > 0.0 && f >= T->flo && f <= T->fhi))
      continue;
    PLFLT x = log10(f);
    iso__line2(x, ylo, x, yhi);
    char lab[16];
    snprintf(lab, sizeof lab, "f%d", j + 1);
    plptex(x, yhi - (j % 2 ? 0.09 : 0.04) * (yhi - ylo), 1.0, 0.0, 0.5, lab);
  }
  pllsty(1);
  plschr(0.0, 0.8);

  int shown[3], zero[3], any_shown = 0; /* does the curve reach the range? */
  for (int k = 0; k < 3; k++) {
    PLFLT x[TR_POINTS], y[TR_POINTS];
    memcpy(x, T->lf, sizeof x);
    shown[k] = 0;
    zero[k] = 1;
    for (int i = 0; i < TR_POINTS; i++) {
      y[i] = T->lt[first + k][i];
      shown[k] |= isfinite(y[i]) && y[i] >= ylo;
      zero[k] &= y[i] == -INFINITY;
    }
    any_shown |= shown[k];
    plcol0(colour[k]);
    plwidth(1.6);
    iso__line_log(TR_POINTS, x, y, NAN);
  }
  plwidth(1.0);
  if (!any_shown) {
    plcol0(C_BLACK);
    plptex(0.5 * (T->wlo + T->whi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5,
           "|T| is zero (below 1e-12) everywhere");
  }

  PLINT opt[4], tcol[4], lcol[4], lsty[4], bcol[4], bpat[4];
  PLFLT lw[4], bsc[4], blw[4];
  PLCHAR_VECTOR text[4];
  static const char *const dof[6] = {"x", "y", "z", "rx", "ry", "rz"};
  static const char *const dof_off[6] = {"x (off scale)",  "y (off scale)",  "z (off scale)",
                                         "rx (off scale)", "ry (off scale)", "rz (off scale)"};
  static const char *const dof_zero[6] = {"x (zero)",  "y (zero)",  "z (zero)",
                                          "rx (zero)", "ry (zero)", "rz (zero)"};
  int nl = 0;
  for (int k = 0; k < 3; k++, nl++) {
    opt[nl] = PL_LEGEND_LINE;
    tcol[nl] = C_BLACK;
    lcol[nl] = colour[k];
    lsty[nl] = 1;
    lw[nl] = 1.6;
    bcol[nl] = C_WHITE;
    bpat[nl] = 0;
    bsc[nl] = 0.5;
    blw[nl] = 1.0;
    text[nl] = shown[k] || !any_shown ? dof[first + k]
               : zero[k]                ? dof_zero[first + k]
                                        : dof_off[first + k];
  }
  if (T->n_bands) {
    opt[nl] = PL_LEGEND_COLOR_BOX;
    tcol[nl] = C_BLACK;
    lcol[nl] = C_BLACK;
    lsty[nl] = 1;
    lw[nl] = 1.0;
    bcol[nl] = C_BAND;
    bpat[nl] = 0;
    bsc[nl] = 0.6;
    blw[nl] = 1.0;
    text[nl] = "band goal";
    nl++;
  }
  PLFLT lgw, lgh;
  pllegend(&lgw, &lgh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_VIEWPORT | PL_POSITION_OUTSIDE | PL_POSITION_RIGHT, 0.015, 0.0, 0.04,
           C_WHITE, C_BLACK, 1, 0, 0, nl, opt, 0.8, 0.7, 1.8, 0.0, tcol, text, bcol, bpat, bsc,
           blw, lcol, lsty, lw, NULL, NULL, NULL, NULL);
}

iso_status iso_plot_transmissibility(const char *path, const iso_modes *modes,
                                     const double zeta[6], int input, double fmin, double fmax,
                                     const iso_design *d)
{
  return iso_plot_transmissibility_loss(path, modes, zeta, NULL, input, fmin, fmax, d);
}

iso_status iso_plot_transmissibility_loss(const char *path, const iso_modes *modes,
                                          const double zeta[6], const double H[6][6], int input,
                                          double fmin, double fmax, const iso_design *d)
{
  if (!path || !*path || !modes || !zeta || input < 0 || input > 2 || !isfinite(fmin) ||
      !isfinite(fmax) || !(fmin > 0.0) || !(fmax > fmin))
    return ISO_EINVAL;
  tr_data *T = calloc(1, sizeof *T);
  if (!T)
    return ISO_ENOMEM;
  T->modes = modes;
  T->d = d;
  T->flo = fmin;
  T->fhi = fmax;
  double l0 = log10(fmin), l1 = log10(fmax);
  for (int i = 0; i < TR_POINTS; i++) {
    double lf = l0 + (l1 - l0) * (double)i / (double)(TR_POINTS - 1);
    double f = i == TR_POINTS - 1 ? fmax : i == 0 ? fmin : pow(10.0, lf);
    T->lf[i] = lf;
    double re[6], im[6];
    int ok = iso_transmissibility_loss(modes, zeta, H, input, f, re, im) == ISO_OK;
    for (int k = 0; k < 6; k++)
      T->lt[k][i] = ok ? iso__log_value(hypot(re[k], im[k]), TR_FLOOR) : NAN;
  }
  T->wlo = l0;
  T->whi = l1;
  size_t ng = d ? iso_design_goal_count(d) : 0;
  for (size_t i = 0; i < ng; i++) {
    double lo, hi;
    T->n_bands += tr_band(T, i, &lo, &hi);
  }

  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, 860);
  if (st == ISO_OK) {
    static const char *const axis[3] = {"x", "y", "z"};
    char title[64];
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    plcol0(C_BLACK);
    plschr(0.0, 1.1);
    snprintf(title, sizeof title, "Transmissibility, base input along %s", axis[input]);
    plptex(0.5, 0.965, 1.0, 0.0, 0.5, title);
    plschr(0.0, 0.8);
    tr_panel(T, 0, 0.53, 0.90, "|T| (G/G)", "CG translations");
    tr_panel(T, 3, 0.09, 0.46, "|T| (rad/s#u2#d per length/s#u2#d)", "CG rotations");
    plcol0(C_BLACK);
    iso__mtext("b", 3.0, 0.5, 0.5, "frequency (Hz)");
    st = iso__pic_end(&pic, path);
  }
  free(T);
  return st;
}
