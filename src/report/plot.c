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
 * ours).  Each public function draws in a child process (plot_child.c)
 * that hands the bytes to the parent, which writes them through
 * iso__file_replace() (a fresh
 * temporary name beside PATH, renamed onto it: outdir.c).
 * PLplot's recoverable errors (plabort) are caught by a handler that marks
 * the picture failed instead of printing.  The svg device writes no dates
 * or random ids, so the same input gives the same bytes.
 *
 * That machinery and the small drawing helpers are shared (plot_int.h)
 * with the files that draw the pictures: plot_layout.c (the layout),
 * plot_curves.c (convergence and transmissibility), plot_env.c and
 * plot_sweep.c.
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

/* Set by on_abort() when PLplot rejected a call (it would print otherwise). */
static int pl_failed;

static void on_abort(PLCHAR_VECTOR msg)
{
  (void)msg;
  pl_failed = 1;
}

void iso__pic_fail(void) { pl_failed = 1; }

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
    st = iso__pic_deliver(path, p->buf, p->len);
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
void iso__world_per_mm(double *wx, double *wy)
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
  iso__world_per_mm(&wx, &wy);
  plarc(x, y, r * wx, r * wy, 0.0, 360.0, 0.0, 1);
}
