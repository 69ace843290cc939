/*
 * html_page.c - report.html: one self-contained page beside report.md.
 *
 * The page's text is report.md's own text (the caller hands over the
 * bytes it wrote there), converted from the small Markdown subset the
 * reports use: "#"/"##" headings, paragraphs, "- " and "1. " lists,
 * tables ("| a | b |" rows, a "|---:|" row giving the alignment), **bold**
 * and `code`.  So every number in the page's tables is the number in
 * report.md, as plain HTML that reads without JavaScript.  A picture line
 * ("![alt](file.svg)") names the file beside the page (no link: the page
 * loads nothing).
 *
 * Beside the text the page carries its data as JSON in a
 * <script type="application/json"> block (every "</" written "<\/"): the
 * model's geometry (body box, CG, isolators with their local axes), the
 * boxes the design's bounds let each isolator's position take, the modes
 * (frequency as report.md prints it, assigned DOF, KED shares, shape),
 * and |T| of the six CG DOFs for base input along x, y and z with the band
 * goals.  The script (page.js), style sheet (page.css), three.js and its
 * OrbitControls (Debian libjs-three) are inlined: the page works from
 * file:// with no network.  Every name from the problem file is user text:
 * HTML-escaped in the text, JSON-escaped in the data.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/frames.h"
#include "isolayout/objective.h"
#include "isolayout/response.h"
#include "model_int.h"
#include "plot_int.h"
#include "report_int.h"

extern const unsigned char iso__page_js[], iso__page_css[], iso__three_js[], iso__orbit_js[];
extern const size_t iso__page_js_len, iso__page_css_len, iso__three_js_len, iso__orbit_js_len;

/* ---- Markdown subset -> HTML ------------------------------------------- */

/* Inline text: **bold**, `code`, everything else escaped. */
static void md_inline(FILE *f, const char *s, size_t n)
{
  int bold = 0, code = 0;
  for (size_t i = 0; i < n; i++) {
    if (!code && s[i] == '*' && i + 1 < n && s[i + 1] == '*') {
      fputs(bold ? "</strong>" : "<strong>", f);
      bold = !bold;
      i++;
    } else if (s[i] == '`') {
      fputs(code ? "</code>" : "<code>", f);
      code = !code;
    } else {
      char c[2] = {s[i], 0};
      iso__html_text(f, c);
    }
  }
  if (code)
    fputs("</code>", f);
  if (bold)
    fputs("</strong>", f);
}

/* The cells of a table row "| a | b |": cell[k], len[k] (trimmed); returns their count. */
static size_t md_cells(const char *s, size_t n, const char *cell[], size_t len[], size_t max)
{
  size_t k = 0, i = 0;
  if (n && s[0] == '|')
    i = 1;
  while (i < n && k < max) {
    size_t j = i;
    while (j < n && s[j] != '|')
      j++;
    if (j == n)
      break; /* text after the last bar is not a cell */
    size_t a = i, b = j;
    while (a < b && s[a] == ' ')
      a++;
    while (b > a && s[b - 1] == ' ')
      b--;
    cell[k] = s + a;
    len[k++] = b - a;
    i = j + 1;
  }
  return k;
}

#define MD_MAX_COLS 32

/* A table: header row, alignment row, body rows (lines[0..n)). */
static void md_table(FILE *f, const char *const *line, const size_t *llen, size_t n,
                     const char *section)
{
  const char *cell[MD_MAX_COLS];
  size_t len[MD_MAX_COLS];
  char align[MD_MAX_COLS];
  size_t nc = n > 1 ? md_cells(line[1], llen[1], cell, len, MD_MAX_COLS) : 0;
  for (size_t c = 0; c < MD_MAX_COLS; c++)
    align[c] = c < nc && len[c] && cell[c][len[c] - 1] == ':' ? (cell[c][0] == ':' ? 'c' : 'r')
                                                              : 'l';
  fputs("<table data-section=\"", f);
  iso__html_text(f, section);
  fputs("\">\n", f);
  for (size_t r = 0; r < n; r++) {
    if (r == 1)
      continue;
    size_t k = md_cells(line[r], llen[r], cell, len, MD_MAX_COLS);
    fputs(r == 0 ? "<thead><tr>" : "<tr>", f);
    for (size_t c = 0; c < k; c++) {
      fprintf(f, "<%s class=\"%c\">", r == 0 ? "th" : "td", align[c]);
      md_inline(f, cell[c], len[c]);
      fprintf(f, "</%s>", r == 0 ? "th" : "td");
    }
    fputs(r == 0 ? "</tr></thead>\n" : "</tr>\n", f);
  }
  fputs("</table>\n", f);
}

typedef enum { BLK_NONE, BLK_P, BLK_UL, BLK_OL } md_block;

static void md_close(FILE *f, md_block *b)
{
  static const char *end[] = {"", "</p>\n", "</ul>\n", "</ol>\n"};
  fputs(end[*b], f);
  *b = BLK_NONE;
}

/* A list item's text after "- " or "12. ", or NULL. */
static const char *md_item(const char *s, size_t n, md_block *kind)
{
  if (n >= 2 && s[0] == '-' && s[1] == ' ') {
    *kind = BLK_UL;
    return s + 2;
  }
  size_t i = 0;
  while (i < n && s[i] >= '0' && s[i] <= '9')
    i++;
  if (i > 0 && i + 1 < n && s[i] == '.' && s[i + 1] == ' ') {
    *kind = BLK_OL;
    return s + i + 2;
  }
  return NULL;
}

/* A picture line "![alt](file)": names the file beside the page. */
static int md_picture(FILE *f, const char *s, size_t n)
{
  const char *mid = n > 4 && s[0] == '!' && s[1] == '[' ? memchr(s, ']', n) : NULL;
  if (!mid || (size_t)(mid - s) + 2 >= n || mid[1] != '(' || s[n - 1] != ')')
    return 0;
  const char *file = mid + 2;
  fputs("<p class=\"pic\">Picture: <code>", f);
  md_inline(f, file, (size_t)(s + n - 1 - file));
  fputs("</code> (", f);
  md_inline(f, s + 2, (size_t)(mid - s - 2));
  fputs("), beside this page.</p>\n", f);
  return 1;
}

static void md_to_html(FILE *f, const char *md)
{
  size_t cap = 64, nl = 0;
  const char **line = malloc(cap * sizeof *line);
  size_t *llen = malloc(cap * sizeof *llen);
  if (!line || !llen)
    goto done;
  for (const char *p = md; *p;) {
    const char *e = strchr(p, '\n');
    size_t n = e ? (size_t)(e - p) : strlen(p);
    if (nl == cap) {
      const char **l2 = realloc(line, 2 * cap * sizeof *line);
      if (l2)
        line = l2;
      size_t *n2 = l2 ? realloc(llen, 2 * cap * sizeof *llen) : NULL;
      if (!n2)
        goto done;
      llen = n2;
      cap *= 2;
    }
    line[nl] = p;
    llen[nl++] = n;
    p += n + (e != NULL);
  }
  md_block b = BLK_NONE;
  char section[128] = "";
  for (size_t i = 0; i < nl; i++) {
    const char *s = line[i];
    size_t n = llen[i];
    md_block kind;
    const char *item;
    if (n == 0) {
      md_close(f, &b);
    } else if (s[0] == '#') {
      md_close(f, &b);
      int level = s[1] == '#' ? 2 : 1;
      size_t skip = (size_t)level + 1 <= n ? (size_t)level + 1 : n;
      snprintf(section, sizeof section, "%.*s", (int)(n - skip), s + skip);
      fprintf(f, "<h%d>", level);
      md_inline(f, s + skip, n - skip);
      fprintf(f, "</h%d>\n", level);
    } else if (s[0] == '|') {
      md_close(f, &b);
      size_t j = i;
      while (j < nl && llen[j] && line[j][0] == '|')
        j++;
      md_table(f, line + i, llen + i, j - i, section);
      i = j - 1;
    } else if ((item = md_item(s, n, &kind)) != NULL) {
      if (b != kind) {
        md_close(f, &b);
        fputs(kind == BLK_UL ? "<ul>\n" : "<ol>\n", f);
        b = kind;
      }
      fputs("<li>", f);
      md_inline(f, item, n - (size_t)(item - s));
      fputs("</li>\n", f);
    } else if (b == BLK_NONE && md_picture(f, s, n)) {
      continue;
    } else {
      if (b == BLK_UL || b == BLK_OL)
        md_close(f, &b);
      fputs(b == BLK_P ? "\n" : "<p>", f);
      b = BLK_P;
      md_inline(f, s, n);
    }
  }
  md_close(f, &b);
done:
  free(line);
  free(llen);
}

/* ---- the page's data --------------------------------------------------- */

static void json_vec3(FILE *f, const double v[3]) { iso__json_array(f, v, 3); }

static void data_isolators(FILE *f, const iso_model *m, const iso_design *d)
{
  size_t n = iso_model_isolator_count(m);
  double (*pos)[3] = calloc(n ? n : 1, sizeof *pos);
  iso_span *span = calloc(n ? n : 1, sizeof *span);
  fputs(", \"isolators\": [", f);
  for (size_t i = 0; i < n; i++) {
    iso_isolator iso;
    double R[3][3];
    iso_model_get_isolator(m, i, &iso);
    if (pos)
      memcpy(pos[i], iso.position, sizeof pos[i]);
    iso__rotation(iso.rotation_deg, R);
    fprintf(f, "%s{\"name\": ", i ? ", " : "");
    iso__json_string(f, iso.name ? iso.name : "");
    fputs(", \"position\": ", f);
    json_vec3(f, iso.position);
    fputs(", \"stiffness\": ", f);
    json_vec3(f, iso.stiffness);
    /* the local axes in the model frame: columns of R, one row each here */
    fputs(", \"axes\": [", f);
    for (int a = 0; a < 3; a++) {
      double col[3] = {R[0][a], R[1][a], R[2][a]};
      fputs(a ? ", " : "", f);
      json_vec3(f, col);
    }
    fputs("]}", f);
  }
  fputs("], \"bounds\": [", f);
  if (pos && span && d) {
    iso__position_spans(d, n, (const double(*)[3])pos, span);
    int first = 1;
    for (size_t i = 0; i < n; i++) {
      if (!span[i].driven[0] && !span[i].driven[1] && !span[i].driven[2])
        continue;
      fprintf(f, "%s{\"isolator\": %zu, \"lo\": ", first ? "" : ", ", i);
      json_vec3(f, span[i].lo);
      fputs(", \"hi\": ", f);
      json_vec3(f, span[i].hi);
      fputs("}", f);
      first = 0;
    }
  }
  fputs("]", f);
  free(pos);
  free(span);
}

static void data_modes(FILE *f, const iso_modes *md, const int assign[6])
{
  fputs(", \"modes\": [", f);
  for (int j = 0; j < 6; j++) {
    char hz[64];
    snprintf(hz, sizeof hz, "%.4f", md->freq_hz[j]); /* as report.md and `modes` print it */
    fprintf(f, "%s{\"frequency_hz\": ", j ? ", " : "");
    iso__json_number(f, md->freq_hz[j]);
    fprintf(f, ", \"frequency_text\": \"%s\", \"dof\": \"%s\", \"ked\": ", hz,
            iso_dof_name(assign[j]));
    iso__json_array(f, md->ked[j], 6);
    fputs(", \"shape\": ", f);
    iso__json_array(f, md->shape[j], 6);
    fputs("}", f);
  }
  fputs("]", f);
}

#define CURVE_POINTS 161

/* A series of CURVE_POINTS values as a JSON array, null where not finite. */
static void json_series(FILE *f, const double *v)
{
  fputs("[", f);
  for (int i = 0; i < CURVE_POINTS; i++)
    if (isfinite(v[i]))
      fprintf(f, "%s%.5g", i ? "," : "", v[i]);
    else
      fprintf(f, "%snull", i ? "," : "");
  fputs("]", f);
}

/* The curves' frequencies: log-spaced over a decade below the lowest mode
 * to a decade above the highest (the range of transmissibility_*.svg). */
static void curve_grid(const iso_modes *md, double hz[CURVE_POINTS])
{
  double fmin = 1e300, fmax = 0;
  for (int j = 0; j < 6; j++)
    if (md->freq_hz[j] > 0) {
      fmin = fmin < md->freq_hz[j] ? fmin : md->freq_hz[j];
      fmax = fmax > md->freq_hz[j] ? fmax : md->freq_hz[j];
    }
  if (fmax <= 0)
    fmin = fmax = 1;
  double lo = log10(fmin / 10), hi = log10(fmax * 10);
  for (int i = 0; i < CURVE_POINTS; i++)
    hz[i] = pow(10, lo + (hi - lo) * i / (CURVE_POINTS - 1));
}

/* |T| of the six CG DOFs for base input along x, y, z. */
static void curves_transmissibility(FILE *f, const iso_modes *md, const double zeta[6],
                                    const double hz[CURVE_POINTS])
{
  for (int in = 0; in < 3; in++) {
    fprintf(f, ", \"%s\": [", iso_dof_name(in));
    for (int k = 0; k < 6; k++) {
      double v[CURVE_POINTS];
      for (int i = 0; i < CURVE_POINTS; i++) {
        double re[6], im[6];
        v[i] = iso_transmissibility(md, zeta, in, hz[i], re, im) == ISO_OK ? hypot(re[k], im[k])
                                                                            : NAN;
      }
      if (k)
        fputs(", ", f);
      json_series(f, v);
    }
    fputs("]", f);
  }
}

/* The total force into the structure per G of base input along x, y, z
 * (iso_base_frf): |F| and |Fx|, |Fy|, |Fz| at the same frequencies, and
 * the weight m g it tends to at low frequency. */
static void curves_force(FILE *f, const iso_model *m, const iso_modes *md, const double zeta[6],
                         const double hz[CURVE_POINTS])
{
  double M[6][6], grav = iso_model_g(m);
  iso_model_mass_matrix(m, M);
  fprintf(f, ", \"force\": {\"unit\": \"%s/G\", \"weight\": ",
          iso_units_force(iso_model_units(m)));
  iso__json_number(f, M[0][0] * grav);
  for (int in = 0; in < 3; in++) {
    double v[4][CURVE_POINTS];
    for (int i = 0; i < CURVE_POINTS; i++) {
      double xr[6], xi[6], tr[6], ti[6];
      int ok = iso_base_frf(m, md, zeta, in, hz[i], xr, xi, tr, ti) == ISO_OK;
      for (int c = 0; c < 3; c++)
        v[1 + c][i] = ok ? grav * hypot(tr[c], ti[c]) : NAN;
      v[0][i] = ok ? grav * sqrt(tr[0] * tr[0] + ti[0] * ti[0] + tr[1] * tr[1] + ti[1] * ti[1] +
                                 tr[2] * tr[2] + ti[2] * ti[2])
                   : NAN;
    }
    fprintf(f, ", \"%s\": [", iso_dof_name(in));
    for (int c = 0; c < 4; c++) {
      if (c)
        fputs(", ", f);
      json_series(f, v[c]);
    }
    fputs("]", f);
  }
  fputs("}", f);
}

/* The band goals to shade behind the curves. */
static void curves_bands(FILE *f, const iso_design *d)
{
  fputs(", \"bands\": [", f);
  size_t ng = d ? iso_design_goal_count(d) : 0;
  int first = 1;
  for (size_t g = 0; g < ng; g++) {
    const iso_goal *goal = iso_design_goal(d, g);
    char buf[160];
    if (goal->kind != ISO_GOAL_BAND)
      continue;
    fprintf(f, "%s{\"lo\": ", first ? "" : ", ");
    iso__json_number(f, goal->min_hz);
    fputs(", \"hi\": ", f);
    iso__json_number(f, goal->max_hz);
    fputs(", \"label\": ", f);
    iso__json_string(f, iso_goal_describe(goal, buf, sizeof buf));
    fputs("}", f);
    first = 0;
  }
  fputs("]", f);
}

/* The curves of report.html: transmissibility and transmitted force for
 * base input along x, y, z, and the band goals. */
static void data_curves(FILE *f, const iso_model *m, const iso_modes *md, const double zeta[6],
                        const iso_design *d)
{
  double hz[CURVE_POINTS];
  curve_grid(md, hz);
  fputs(", \"curves\": {\"f\": [", f);
  for (int i = 0; i < CURVE_POINTS; i++)
    fprintf(f, "%s%.5g", i ? "," : "", hz[i]);
  fputs("]", f);
  curves_transmissibility(f, md, zeta, hz);
  curves_force(f, m, md, zeta, hz);
  fputs("}", f);
  curves_bands(f, d);
}

#define ENV_POINTS 600

/* One environment's curves, every k-th point so that at most ENV_POINTS
 * remain (the CSV beside the page holds them all). */
static void data_environment(FILE *f, const iso_environment *e, const iso_env_result *r)
{
  static const char *const xlabel[] = {
      [ISO_ENV_PSD] = "frequency (Hz); response PSD of the CG DOFs and the input (G^2/Hz; rotations (rad/s^2)^2/Hz)",
      [ISO_ENV_HALF_SINE] = "time (s); absolute acceleration of the CG DOFs and the input (G; rotations rad/s^2)",
      [ISO_ENV_TIME_HISTORY] = "time (s); absolute acceleration of the CG DOFs and the input (G; rotations rad/s^2)",
      [ISO_ENV_SINE] = "frequency (Hz); amplitude of the CG DOFs and the input (G; rotations rad/s^2)",
      [ISO_ENV_STATIC] = ""};
  fputs("{\"name\": ", f);
  iso__json_string(f, e->name);
  fprintf(f, ", \"kind\": \"%s\"", iso_env_kind_name(e->kind));
  if (!r->n_curve || !r->curve_x) {
    fputs("}", f);
    return;
  }
  size_t step = (r->n_curve + ENV_POINTS - 1) / ENV_POINTS;
  int log = e->kind == ISO_ENV_PSD || e->kind == ISO_ENV_SINE;
  fprintf(f, ", \"log\": %s, \"xlabel\": ", log ? "true" : "false");
  iso__json_string(f, e->kind >= 0 && e->kind <= ISO_ENV_STATIC ? xlabel[e->kind] : "");
  const double *rows[8] = {r->curve_x, r->curve_input};
  for (int k = 0; k < 6; k++)
    rows[2 + k] = r->curve[k];
  for (int c = 0; c < 8; c++) {
    fputs(c == 0 ? ", \"x\": [" : c == 1 ? "], \"input\": [" : c == 2 ? "], \"cg\": [[" : "], [", f);
    for (size_t i = 0, k = 0; i < r->n_curve; i += step, k++) {
      double v = rows[c] ? rows[c][i] : NAN;
      if (isfinite(v))
        fprintf(f, "%s%.5g", k ? "," : "", v);
      else
        fprintf(f, "%snull", k ? "," : "");
    }
  }
  fputs("]]}", f);
}

#define SWEEP_ROWS 4000

static void json_column(FILE *f, const double *v, size_t n, size_t step)
{
  fputc('[', f);
  for (size_t r = 0, k = 0; r < n; r += step, k++) {
    if (isfinite(v[r]))
      fprintf(f, "%s%.6g", k ? "," : "", v[r]);
    else
      fprintf(f, "%snull", k ? "," : "");
  }
  fputc(']', f);
}

/* A sweep's frequencies and parameters, every k-th row so that at most
 * SWEEP_ROWS remain (results.csv beside the page holds them all). */
static void data_sweep(FILE *f, const iso__html_sweep *sw)
{
  size_t step = (sw->n_rows + SWEEP_ROWS - 1) / SWEEP_ROWS;
  step = step ? step : 1;
  fprintf(f, ", \"sweep\": {\"cases\": %zu, \"shown_every\": %zu, \"f\": [", sw->n_rows, step);
  for (int j = 0; j < 6; j++) {
    fputs(j ? ", " : "", f);
    json_column(f, sw->f[j], sw->n_rows, step);
  }
  fputs("], \"parameters\": [", f);
  for (size_t c = 0; c < sw->n_param; c++) {
    fputs(c ? ", {\"name\": " : "{\"name\": ", f);
    iso__json_string(f, sw->param_name[c]);
    fputs(", \"values\": ", f);
    json_column(f, sw->param[c], sw->n_rows, step);
    fputs("}", f);
  }
  fputs("]}", f);
}

/* A trade-off's points: objective 1 and 2, on the front or not. */
static void data_pareto(FILE *f, const iso__html_pareto *pa)
{
  fputs(", \"pareto\": {\"names\": [", f);
  iso__json_string(f, pa->name[0]);
  fputs(", ", f);
  iso__json_string(f, pa->name[1]);
  fputs("], \"points\": [", f);
  for (size_t i = 0; i < pa->n; i++) {
    fprintf(f, "%s{\"point\": %zu, \"a\": ", i ? ", " : "", pa->label[i]);
    iso__json_number(f, pa->v[0][i]);
    fputs(", \"b\": ", f);
    iso__json_number(f, pa->v[1][i]);
    fprintf(f, ", \"front\": %d}", pa->front[i] ? 1 : 0);
  }
  fputs("]}", f);
}

static void page_data(FILE *f, const iso__html_page *pg)
{
  const iso_model *m = pg->model;
  double cg[3];
  iso_model_get_cg(m, cg);
  fputs("{\"title\": ", f);
  iso__json_string(f, pg->title);
  fputs(", \"length_unit\": ", f);
  iso__json_string(f, iso_units_length(iso_model_units(m)));
  fputs(", \"cg\": ", f);
  json_vec3(f, cg);
  double size[3];
  fputs(", \"body_size\": ", f);
  if (iso_model_get_body_size(m, size) == ISO_OK)
    json_vec3(f, size);
  else
    fputs("null", f);
  /* The crank axis and the torque roll axis through the CG, as [point,
   * direction] pairs page.js draws (null without a crank axis). */
  double crank[3], tra[3];
  if (iso_model_get_crank_axis(m, crank) == ISO_OK && iso_model_tra(m, tra, NULL) == ISO_OK) {
    fputs(", \"crank_axis\": [", f);
    json_vec3(f, cg);
    fputs(", ", f);
    json_vec3(f, crank);
    fputs("], \"tra\": [", f);
    json_vec3(f, cg);
    fputs(", ", f);
    json_vec3(f, tra);
    fputs("]", f);
  } else
    fputs(", \"crank_axis\": null, \"tra\": null", f);
  data_isolators(f, m, pg->design);
  if (pg->modes) {
    int assign[6];
    if (pg->assignment)
      memcpy(assign, pg->assignment, sizeof assign);
    else
      iso_assign_modes(pg->modes->ked, assign);
    data_modes(f, pg->modes, assign);
    double zeta[6];
    if (iso_model_get_damping(m, zeta) == ISO_OK)
      data_curves(f, m, pg->modes, zeta, pg->design);
  }
  fputs(", \"environments\": [", f);
  for (size_t e = 0; e < pg->n_env; e++) {
    fputs(e ? ", " : "", f);
    data_environment(f, pg->env[e], pg->env_res[e]);
  }
  fputs("]", f);
  if (pg->sweep)
    data_sweep(f, pg->sweep);
  if (pg->pareto)
    data_pareto(f, pg->pareto);
  fputs("}", f);
}

/* ---- the page ---------------------------------------------------------- */

static void raw(FILE *f, const unsigned char *s, size_t n) { fwrite(s, 1, n, f); }

static const char page_view[] =
    "<section id=\"view\" class=\"js\">\n"
    "<div id=\"scene\"></div>\n"
    "<div id=\"panel\">\n"
    "<div class=\"row\">View: <button data-view=\"front\">front (X-Z)</button>"
    "<button data-view=\"side\">side (Y-Z)</button><button data-view=\"top\">top (X-Y)"
    "</button><button data-view=\"iso\">3D</button></div>\n"
    "<div class=\"row\">Mode: <span id=\"mode-buttons\"></span></div>\n"
    "<div class=\"row\"><button id=\"play\">pause</button> amplitude "
    "<input id=\"amplitude\" type=\"range\" min=\"0\" max=\"1\" step=\"0.01\" value=\"0.5\">"
    "</div>\n"
    "<div id=\"mode-info\"><div>Mode <span id=\"mode-number\"></span>: "
    "<span id=\"mode-frequency\"></span> Hz, assigned DOF <span id=\"mode-dof\"></span></div>"
    "<div id=\"ked-bars\"></div></div>\n"
    "</div>\n</section>\n"
    "<section id=\"curves\" class=\"js\"><h2>Transmissibility</h2>\n"
    "<div class=\"row\">Base input along: <button data-input=\"x\">x</button>"
    "<button data-input=\"y\">y</button><button data-input=\"z\">z</button></div>\n"
    "<div id=\"plot\"></div>\n"
    "<h3 id=\"force-heading\">Transmitted force</h3><div id=\"force-plot\" class=\"plot\"></div>"
    "</section>\n"
    "<section id=\"environments\" class=\"js\" hidden><h2>Environments</h2>"
    "<div id=\"env-plots\"></div></section>\n"
    "<section id=\"sweep\" class=\"js\" hidden><h2>Cases</h2>"
    "<div id=\"sweep-plots\"></div></section>\n"
    "<noscript><p>The 3D view, the mode animation and the curves need JavaScript; the "
    "tables below are plain HTML.</p></noscript>\n";

iso_status iso__html_page_write(iso_outdir *od, const char *name, const iso__html_page *pg)
{
  iso_outfile *of = NULL;
  iso_status st = iso_outdir_begin(od, name, &of);
  if (st != ISO_OK)
    return st; /* ISO_EIO, or ISO_ENOMEM */
  FILE *f = iso_outfile_stream(of);
  /* The policy forbids every load: the page is one file, also where a
   * name from the problem file would try to be markup. */
  fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
        "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n"
        "<title>", f);
  iso__html_text(f, pg->title);
  fputs("</title>\n<style>\n", f);
  raw(f, iso__page_css, iso__page_css_len);
  fputs("</style>\n</head>\n<body>\n", f);
  fputs(page_view, f);
  if (pg->pareto)
    fputs("<section id=\"tradeoff\" class=\"js\" hidden><h2>Trade-off</h2>"
          "<div id=\"tradeoff-plot\" class=\"plot\"></div></section>\n",
          f);
  fputs("<main id=\"report\">\n", f);
  md_to_html(f, pg->markdown);
  fputs("</main>\n<pre id=\"selftest-result\" hidden></pre>\n", f);
  fputs("<script type=\"application/json\" id=\"iso-data\">", f);
  page_data(f, pg);
  fputs("</script>\n<script>\n", f);
  raw(f, iso__three_js, iso__three_js_len);
  fputs("\n</script>\n<script>\n", f);
  raw(f, iso__orbit_js, iso__orbit_js_len);
  fputs("\n</script>\n<script>\n", f);
  raw(f, iso__page_js, iso__page_js_len);
  fputs("\n</script>\n</body>\n</html>\n", f);
  return iso_outfile_end(of, 1); /* ISO_EIO, or ISO_ENOMEM */
}
