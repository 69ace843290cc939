/*
 * plot_static.c - the picture of a static environment's response
 * (plot_env.c draws its title; plot_env_int.h): a bar per isolator, its
 * largest local-axis |deflection| over its sway space (red above 1), with
 * the line at 1.0 labelled "sway space" where no bar or value is in the
 * way; isolators without a sway space show their deflection in grey on a
 * second (right) scale whose top stays below the line, or on the only
 * scale when none has one.  Names under the bars, upright and every k-th
 * when they would crowd; past 300 isolators each series is one stepped
 * outline instead of separate bars.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "isolayout/model.h"
#include "plot_env_int.h"
#include "plot_int.h"

/* ---- static: a bar per isolator ---------------------------------------------- */

/* Bars at most this many; past it each series is one stepped outline. */
#define BAR_MAX 300
/* Isolator names across under their bars at most this many; past it
 * upright, every k-th when they would crowd. */
#define NAME_MAX_HORIZONTAL 16

/* Draws series v[n] (NAN: no bar) in world y = v * scale, the part above
 * cut (when finite) in colour over. */
static void bars(const double *v, size_t n, double scale, double cut, PLINT colour,
                 PLINT over, PLFLT *px, PLFLT *py)
{
  if (n <= BAR_MAX) {
    for (size_t i = 0; i < n; i++) {
      if (!isfinite(v[i]))
        continue;
      double y = v[i] * scale, c = isfinite(cut) && y > cut ? cut : y;
      PLFLT x0 = (PLFLT)i + 0.15, x1 = (PLFLT)i + 0.85;
      PLFLT bx[4] = {x0, x1, x1, x0}, by[4] = {0.0, 0.0, c, c};
      plcol0(colour);
      if (c > 0.0)
        plfill(4, bx, by);
      if (y > c) {
        PLFLT ox[4] = {x0, x1, x1, x0}, oy[4] = {c, c, y, y};
        plcol0(over);
        plfill(4, ox, oy);
      }
    }
    return;
  }
  /* stepped outlines: [0, min(v, cut)] and [cut, v] where v > cut */
  for (int part = 0; part < 2; part++) {
    if (part == 1 && !isfinite(cut))
      break;
    size_t k = 0;
    double base = part ? cut : 0.0;
    px[k] = 0.0;
    py[k++] = base;
    int any = 0;
    for (size_t i = 0; i < n; i++) {
      double y = isfinite(v[i]) ? v[i] * scale : base;
      if (part == 0 && isfinite(cut) && y > cut)
        y = cut;
      if (y < base)
        y = base;
      any |= y > base;
      px[k] = (PLFLT)i;
      py[k++] = y;
      px[k] = (PLFLT)(i + 1);
      py[k++] = y;
    }
    px[k] = (PLFLT)n;
    py[k++] = base;
    if (any) {
      plcol0(part ? over : colour);
      plfill((PLINT)k, px, py);
    }
  }
}

/* Isolator i's name for the axis, escaped for PLplot; longer than cut
 * characters, its head and tail around an ellipsis (the tail is what
 * tells "mount_12" from "mount_13").  Returns its length in characters. */
static size_t bar_name(const iso_model *m, size_t i, size_t cut, char *t, size_t cap)
{
  iso_isolator iso;
  char name[256], out[512];
  if (iso_model_get_isolator(m, i, &iso) == ISO_OK && iso.name && iso.name[0])
    snprintf(name, sizeof name, "%s", iso.name);
  else
    snprintf(name, sizeof name, "%zu", i + 1);
  size_t start[256], chars = 0; /* byte offset of each character (UTF-8 stays whole) */
  for (size_t b = 0; name[b]; b++)
    if (((unsigned char)name[b] & 0xC0) != 0x80)
      start[chars++] = b;
  if (cut >= 3 && chars > cut) {
    size_t head = (cut - 1) / 2, tail = cut - 1 - head;
    size_t hb = start[head], tb = start[chars - tail];
    memcpy(out, name, hb);
    memcpy(out + hb, "\xe2\x80\xa6", 3); /* an ellipsis */
    snprintf(out + hb + 3, sizeof out - hb - 3, "%s", name + tb);
    chars = cut;
  } else {
    snprintf(out, sizeof out, "%s", name);
  }
  iso__pl_escape(t, cap, out);
  return chars;
}

/* Character height (mm) at scale s. */
static double char_mm(PLFLT s)
{
  PLFLT def, ht;
  plschr(0.0, s);
  plgchr(&def, &ht);
  return ht;
}

/* A glyph's width over its height, generously (sans-serif averages less). */
#define GLYPH_WIDTH 0.75
#define NAME_SCALE_H 0.65 /* names across, under the bars */
#define NAME_SCALE_V 0.55 /* names upright, when many */
#define NAME_CUT_H 10
#define NAME_CUT_V 12

/* Deflections are drawn times 10^-p, p a multiple of 3 that puts the
 * largest in [1, 1000) so that the tick labels stay short (PLplot's own
 * "(x10^-3)" lands far from its axis); the axis says "(10^p in)". */
static double length_axis(double dmax, const char *unit, const char *what, char *label,
                          size_t cap)
{
  int p = 0;
  if (dmax > 0.0 && isfinite(dmax))
    p = 3 * (int)floor(log10(dmax) / 3.0 + 1e-9);
  p = p < -12 ? -12 : p > 12 ? 12 : p;
  if (p == 0)
    snprintf(label, cap, "%s (%s)", what, unit);
  else
    snprintf(label, cap, "%s (10#u%d#d %s)", what, p, unit);
  return pow(10.0, -p);
}

/* The static picture's state, step to step: the series, the names'
 * layout, the scales. */
typedef struct static_pic {
  const iso_model *m;
  const iso_env_result *res;
  const char *len_unit;             /* the model's length unit */
  size_t n;                         /* isolators */
  double *frac, *defl, *other;      /* [n] sway fraction, deflection, others' deflection */
  PLFLT *px, *py;                   /* [2 n + 4] outline scratch */
  int n_frac, n_other;              /* isolators with a sway fraction; the others */
  double fmax, dmax, dmax_other;    /* largest fraction, deflection, others' deflection */
  size_t worst;                     /* the isolator of fmax, or n */
  double ph, slot_mm, label_disp;   /* page height (mm), a bar's slot (mm), x label offset */
  PLFLT vy0;                        /* viewport bottom */
  int vertical;                     /* names upright */
  size_t step;                      /* every step-th name */
  double ytop, dscale, oscale;      /* world top; deflection and others' scales */
  int values;                       /* values above the bars */
} static_pic;

/* Each isolator's largest local-axis |deflection| and sway fraction;
 * without a sway space, an isolator's deflection goes on the second
 * scale when others have one. */
static void static_series(static_pic *S)
{
  const iso_env_result *R = S->res;
  const size_t n = S->n;
  S->worst = n;
  for (size_t i = 0; i < n; i++) {
    double d = NAN;
    for (int l = 0; l < 3; l++) {
      double v = fabs(R->iso[i].deflection[l]);
      if (isfinite(v) && !(v <= d))
        d = v;
    }
    S->defl[i] = d;
    double f = R->iso[i].sway_fraction;
    S->frac[i] = isfinite(f) && f >= 0.0 ? f : NAN;
    if (!isnan(S->frac[i])) {
      S->n_frac++;
      if (S->worst == n || S->frac[i] > S->fmax) {
        S->fmax = S->frac[i];
        S->worst = i;
      }
    }
    if (isfinite(d) && d > S->dmax)
      S->dmax = d;
  }
  for (size_t i = 0; i < n; i++) {
    S->other[i] = S->n_frac && isnan(S->frac[i]) ? S->defl[i] : NAN;
    if (!isnan(S->other[i])) {
      S->n_other++;
      S->dmax_other = S->other[i] > S->dmax_other ? S->other[i] : S->dmax_other;
    }
  }
}

/* The names: across when they fit under their bars, else upright and
 * every step-th; the bottom margin makes room for them.  Sets the
 * viewport. */
static void static_names_layout(static_pic *S)
{
  const size_t n = S->n;
  PLFLT s0, s1, s2, s3;
  plgspa(&s0, &s1, &s2, &s3);
  double pw = s1 - s0;
  S->ph = s3 - s2;
  PLFLT vx0 = 0.11, vx1 = S->n_other ? 0.86 : 0.94;
  double width_mm = (vx1 - vx0) * pw;
  S->slot_mm = width_mm / (double)(n ? n : 1);
  double ht_h = char_mm(NAME_SCALE_H), ht_v = char_mm(NAME_SCALE_V), ht_l = char_mm(0.8);
  char t[160];
  size_t widest = 0;
  for (size_t i = 0; i < n && n <= NAME_MAX_HORIZONTAL; i++) {
    size_t c = bar_name(S->m, i, NAME_CUT_H, t, sizeof t);
    widest = c > widest ? c : widest;
  }
  S->vertical =
      n > NAME_MAX_HORIZONTAL || (double)widest * GLYPH_WIDTH * ht_h > 0.92 * S->slot_mm;
  S->step = 1;
  if (S->vertical) {
    size_t most = (size_t)(width_mm / (1.5 * ht_v));
    most = most < 1 ? 1 : most;
    S->step = n > most ? (n + most - 1) / most : 1;
    widest = 0;
    for (size_t i = 0; i < n; i += S->step) {
      size_t c = bar_name(S->m, i, NAME_CUT_V, t, sizeof t);
      widest = c > widest ? c : widest;
    }
  }
  double names_mm = S->vertical ? (0.6 + GLYPH_WIDTH * (double)widest) * ht_v : 2.4 * ht_h;
  S->label_disp = S->vertical ? names_mm / ht_l + 1.4 : 3.0;
  PLFLT vy0 = (names_mm + 2.8 * ht_l) / S->ph + 0.02;
  S->vy0 = vy0 < 0.14 ? 0.14 : vy0 > 0.5 ? 0.5 : vy0;
  plschr(0.0, 0.8);
  plvpor(vx0, vx1, S->vy0, 0.86);
}

/* Scales: fractions (left) with the others' deflections on the right,
 * their tallest at 0.75 so that none reaches the sway-space line; or the
 * deflections alone.  Draws the window, grid and axes. */
static void static_axes(static_pic *S)
{
  double omult = 1.0;
  char ylabel[96], olabel[96];
  S->dscale = 1.0;
  S->oscale = 1.0;
  if (S->n_frac) {
    S->ytop = S->fmax * 1.1 > 1.15 ? S->fmax * 1.1 : 1.15;
    snprintf(ylabel, sizeof ylabel, "max |deflection| / sway space");
    S->oscale = S->dmax_other > 0.0 ? 0.75 / S->dmax_other : 1.0;
    omult = length_axis(S->dmax_other, S->len_unit, "max |deflection|, no sway space",
                        olabel, sizeof olabel);
  } else {
    S->dscale = length_axis(S->dmax, S->len_unit, "max |deflection|", ylabel, sizeof ylabel);
    S->ytop = S->dmax > 0.0 ? S->dmax * S->dscale * 1.1 : 1.0;
  }
  double xhi = S->n ? (double)S->n : 1.0;
  plwind(0.0, xhi, 0.0, S->ytop);
  plcol0(C_GRID); /* a grid across only: the bars are the x axis */
  plwidth(0.5);
  plbox("", 0.0, 0, "g", 0.0, 0);
  plcol0(C_BLACK);
  plwidth(1.0);
  plbox("bc", 0.0, 0, "bcnstv", 0.0, 0);
  if (S->n_other) { /* the second scale on the right */
    plwind(0.0, xhi, 0.0, S->ytop / S->oscale * omult);
    plcol0(C_BLACK);
    plbox("", 0.0, 0, "cmstv", 0.0, 0);
    iso__mtext("r", 4.6, 0.5, 0.5, olabel);
    plwind(0.0, xhi, 0.0, S->ytop);
  }
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
}

/* The sway-space limit at 1, labelled at the rightmost place (quarter-slot
 * steps) where the label clears every bar and value; the right end when
 * there is none. */
static void static_limit(const static_pic *S, double vh)
{
  const size_t n = S->n;
  double xhi = n ? (double)n : 1.0, ytop = S->ytop;
  plcol0(C_BLACK);
  plwidth(1.2);
  pllsty(2);
  iso__line2(0.0, 1.0, xhi, 1.0);
  pllsty(1);
  plwidth(1.0);
  static const char label[] = "sway space";
  double w = ((double)(sizeof label - 1) * GLYPH_WIDTH * char_mm(0.65) + 2.0) / S->slot_mm;
  double margin = 0.01 * xhi, *top = S->px; /* px is free again: the bars are drawn */
  for (size_t i = 0; i < n; i++) {
    double y = !isnan(S->frac[i])        ? S->frac[i]
               : isfinite(S->other[i]) ? S->other[i] * S->oscale
                                       : 0.0;
    top[i] = y + (S->values ? 0.015 * ytop + 1.2 * vh : 0.0);
  }
  double at = xhi - margin - w; /* left end of the label */
  int found = 0;
  for (double x = xhi - margin - w; x >= margin - 1e-9 && !found; x -= 0.25) {
    size_t i0 = x > 0.0 ? (size_t)x : 0, i1 = (size_t)ceil(x + w);
    int clear = 1;
    for (size_t i = i0; i < i1 && i < n && clear; i++)
      clear = top[i] <= 1.0;
    if (clear) {
      at = x;
      found = 1;
    }
  }
  if (!found || w > xhi - 2.0 * margin)
    at = xhi - margin - w;
  plschr(0.0, 0.65);
  plptex(at + w, 1.0 + 0.012 * ytop, 1.0, 0.0, 1.0, label);
}

/* Each bar's value above it: a fraction, or a deflection with its unit. */
static void static_values(const static_pic *S)
{
  const char *unit = S->len_unit;
  plschr(0.0, 0.55);
  plcol0(C_BLACK);
  for (size_t i = 0; i < S->n; i++) {
    double v, y;
    char v_text[48];
    if (!S->n_frac || !isnan(S->frac[i])) {
      v = S->n_frac ? S->frac[i] : S->defl[i];
      y = S->n_frac ? v : v * S->dscale;
      if (S->n_frac)
        snprintf(v_text, sizeof v_text, "%.2f", v);
      else
        snprintf(v_text, sizeof v_text, "%.3g %s", v, unit);
    } else {
      v = S->other[i];
      y = v * S->oscale;
      snprintf(v_text, sizeof v_text, "%.3g %s", v, unit);
    }
    if (!isfinite(v)) {
      snprintf(v_text, sizeof v_text, "n/a");
      y = 0.0;
    }
    iso__text_at((PLFLT)i + 0.5, y + 0.015 * S->ytop, 0.5, v_text);
  }
  plschr(0.0, 0.8);
}

/* The isolators' names under their bars (or "no isolators") and the x
 * axis's label. */
static void static_names(const static_pic *S)
{
  const size_t n = S->n, step = S->step;
  char t[160];
  plcol0(C_BLACK);
  if (n == 0) {
    plptex(0.5, 0.5 * S->ytop, 1.0, 0.0, 0.5, "no isolators"); /* x from 0 to 1 */
  } else {
    plschr(0.0, S->vertical ? NAME_SCALE_V : NAME_SCALE_H);
    for (size_t i = 0; i < n; i += step) {
      if (bar_name(S->m, i, S->vertical ? NAME_CUT_V : NAME_CUT_H, t, sizeof t) == 0 || !t[0])
        continue;
      PLFLT pos = ((PLFLT)i + 0.5) / (PLFLT)n;
      if (S->vertical)
        plmtex("bv", 0.6, pos, 1.0, t);
      else
        plmtex("b", 1.4, pos, 0.5, t);
    }
    plschr(0.0, 0.8);
  }
  char xl[64];
  if (step > 1)
    snprintf(xl, sizeof xl, "isolator (every %zu%s named)", step,
             step % 10 == 1 && step % 100 != 11   ? "st"
             : step % 10 == 2 && step % 100 != 12 ? "nd"
             : step % 10 == 3 && step % 100 != 13 ? "rd"
                                                  : "th");
  else
    snprintf(xl, sizeof xl, "isolator");
  iso__mtext("b", S->label_disp, 0.5, 0.5, xl);
}

/* The line over the bars: the most used isolator. */
static void static_subtitle(const static_pic *S)
{
  char sub[400];
  if (S->n_frac && S->worst < S->n) {
    char esc[160];
    bar_name(S->m, S->worst, 24, esc, sizeof esc);
    snprintf(sub, sizeof sub,
             "largest local-axis |deflection| per isolator; most used: %s, %.2f of its sway "
             "space",
             esc, S->fmax);
  } else {
    snprintf(sub, sizeof sub,
             "largest local-axis |deflection| per isolator; no isolator has a sway space");
  }
  plschr(0.0, 0.7);
  iso__mtext("t", 0.8, 0.5, 0.5, sub);
  plschr(0.0, 0.8);
}

/* A bar per isolator: the series, the names' room, the scales and axes,
 * the bars, the sway-space limit, the values, the names, the subtitle. */
void iso__plot_static(const iso_model *m, const iso_env_result *res, const char *len_unit,
                      const iso__bar_work *W)
{
  static_pic S = {.m = m,
                  .res = res,
                  .len_unit = len_unit,
                  .n = res->n_iso,
                  .frac = W->frac,
                  .defl = W->defl,
                  .other = W->other,
                  .px = W->px,
                  .py = W->py};
  static_series(&S);
  static_names_layout(&S);
  static_axes(&S);
  if (S.n_frac)
    bars(S.frac, S.n, 1.0, 1.0, C_BAR, C_BAR_OVER, S.px, S.py);
  else
    bars(S.defl, S.n, S.dscale, NAN, C_BAR, C_BAR_OVER, S.px, S.py);
  if (S.n_other)
    bars(S.other, S.n, S.oscale, NAN, C_BAR_OTHER, C_BAR_OTHER, S.px, S.py);
  S.values = S.n <= 24 && !S.vertical; /* their values above the bars */
  double vh = char_mm(0.55) / ((0.86 - S.vy0) * S.ph) * S.ytop; /* a value's height, world */
  if (S.n_frac)
    static_limit(&S, vh);
  plschr(0.0, 0.8);
  if (S.values)
    static_values(&S);
  static_names(&S);
  static_subtitle(&S);
}
