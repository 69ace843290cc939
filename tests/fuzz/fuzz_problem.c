/*
 * fuzz_problem.c - libFuzzer target for the problem-file loader.
 *
 * Contract checked (abort() on violation, so libFuzzer records a crash):
 *   - iso_problem_load_string() returns ISO_OK or a failure status with a
 *     diagnostic whose line and column are >= 1 and whose message is one
 *     non-empty line without ASCII control characters;
 *   - on ISO_OK the out pointer is set; on failure it is NULL;
 *   - a loaded problem's modes can be solved (any status is fine, but never
 *     a crash or UB); with a design section the objective is evaluated
 *     once at the design's start point (with the gradient);
 *   - iso_problem_write() of a loaded problem gives text that loads again
 *     with ISO_OK, to the same model (report.h promises "reads back to the
 *     same model": every number is written with %.17g).
 * Crashes, UB, leaks, timeouts and memory blow-ups are caught by the
 * sanitizers and libFuzzer's -timeout / -rss_limit_mb.
 *
 * Build: tests/fuzz/build.sh; see tests/fuzz/README.md.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/design.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/objective.h"
#include "isolayout/problem.h"
#include "isolayout/report.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void violation(const char *what, const iso_diag *d, const char *text, size_t len)
{
  fprintf(stderr, "\n*** fuzz_problem invariant violated: %s\n", what);
  if (d)
    fprintf(stderr, "*** diag: %s:%d:%d: [%s]\n", d->file, d->line, d->column, d->message);
  if (text) {
    fprintf(stderr, "*** text (%zu bytes):\n", len);
    fwrite(text, 1, len, stderr);
    fputc('\n', stderr);
  }
  abort();
}

static void check_diag(iso_status st, const iso_diag *d, const char *text, size_t len)
{
  if (st != ISO_EPARSE && st != ISO_EIO && st != ISO_ENOMEM)
    violation("unexpected failure status", d, text, len);
  if (d->line < 1 || d->column < 1)
    violation("diagnostic line/column < 1", d, text, len);
  size_t n = strnlen(d->message, sizeof d->message);
  if (n == sizeof d->message)
    violation("diagnostic message not NUL-terminated", d, text, len);
  if (n == 0)
    violation("empty diagnostic message", d, text, len);
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)d->message[i];
    if (c < 0x20 || c == 0x7f)
      violation("control character in diagnostic message", d, text, len);
  }
}

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0 || a == b; }

/* The model read back from the written file must equal the original. */
static void compare_models(const iso_model *a, const iso_model *b, const char *text,
                           size_t len)
{
  if (iso_model_units(a) != iso_model_units(b))
    violation("round trip: units differ", NULL, text, len);
  if (strcmp(iso_model_name(a), iso_model_name(b)) != 0)
    violation("round trip: name differs", NULL, text, len);
  if (!same(iso_model_gravity(a), iso_model_gravity(b)))
    violation("round trip: gravity differs", NULL, text, len);
  if (!same(iso_model_mass(a), iso_model_mass(b)))
    violation("round trip: mass differs", NULL, text, len);
  double Ja[3][3], Jb[3][3], ca[3], cb[3];
  iso_model_get_inertia(a, Ja);
  iso_model_get_inertia(b, Jb);
  iso_model_get_cg(a, ca);
  iso_model_get_cg(b, cb);
  for (int i = 0; i < 3; i++) {
    if (!same(ca[i], cb[i]))
      violation("round trip: cg differs", NULL, text, len);
    for (int j = 0; j < 3; j++)
      if (!same(Ja[i][j], Jb[i][j]))
        violation("round trip: inertia differs", NULL, text, len);
  }
  size_t n = iso_model_isolator_count(a);
  if (n != iso_model_isolator_count(b))
    violation("round trip: isolator count differs", NULL, text, len);
  for (size_t i = 0; i < n; i++) {
    iso_isolator x, y;
    if (iso_model_get_isolator(a, i, &x) || iso_model_get_isolator(b, i, &y))
      violation("round trip: iso_model_get_isolator failed", NULL, text, len);
    if (strcmp(x.name, y.name) != 0)
      violation("round trip: isolator name differs", NULL, text, len);
    for (int k = 0; k < 3; k++)
      if (!same(x.position[k], y.position[k]) || !same(x.stiffness[k], y.stiffness[k]) ||
          !same(x.rotation_deg[k], y.rotation_deg[k]))
        violation("round trip: isolator field differs", NULL, text, len);
  }
  double za[6], zb[6];
  iso_status sa = iso_model_get_damping(a, za), sb = iso_model_get_damping(b, zb);
  if (sa != sb)
    violation("round trip: damping presence differs", NULL, text, len);
  if (sa == ISO_OK)
    for (int j = 0; j < 6; j++)
      if (!same(za[j], zb[j]))
        violation("round trip: damping differs", NULL, text, len);
}

static void compare_designs(const iso_design *a, const iso_design *b, const char *text,
                            size_t len)
{
  if (!a != !b)
    violation("round trip: design presence differs", NULL, text, len);
  if (!a)
    return;
  size_t nv = iso_design_variable_count(a);
  if (nv != iso_design_variable_count(b))
    violation("round trip: variable count differs", NULL, text, len);
  for (size_t i = 0; i < nv; i++) {
    const iso_variable *x = iso_design_variable(a, i), *y = iso_design_variable(b, i);
    if (strcmp(x->name, y->name) != 0 || x->n_links != y->n_links || !same(x->lo, y->lo) ||
        !same(x->hi, y->hi) || !same(x->start, y->start))
      violation("round trip: variable differs", NULL, text, len);
    for (size_t l = 0; l < x->n_links; l++)
      if (x->links[l].isolator != y->links[l].isolator ||
          x->links[l].field != y->links[l].field || x->links[l].factor != y->links[l].factor)
        violation("round trip: variable link differs", NULL, text, len);
  }
  size_t ng = iso_design_goal_count(a);
  if (ng != iso_design_goal_count(b))
    violation("round trip: goal count differs", NULL, text, len);
  for (size_t i = 0; i < ng; i++) {
    const iso_goal *x = iso_design_goal(a, i), *y = iso_design_goal(b, i);
    if (x->kind != y->kind || !same(x->weight, y->weight) || x->hard != y->hard ||
        x->modes != y->modes || x->dof != y->dof || x->mode != y->mode ||
        x->dofs != y->dofs || !same(x->min_hz, y->min_hz) || !same(x->max_hz, y->max_hz) ||
        !same(x->hz, y->hz) || !same(x->tolerance, y->tolerance) ||
        !same(x->min_fraction, y->min_fraction) || !same(x->min_ratio, y->min_ratio))
      violation("round trip: goal differs", NULL, text, len);
  }
  const iso_optimizer_settings *p = iso_design_settings(a), *q = iso_design_settings(b);
  if (strcmp(p->algorithm, q->algorithm) != 0 ||
      strcmp(p->local_algorithm, q->local_algorithm) != 0 ||
      p->max_evaluations != q->max_evaluations || !same(p->max_seconds, q->max_seconds) ||
      p->seed != q->seed)
    violation("round trip: optimizer settings differ", NULL, text, len);
}

static void exercise(const iso_problem *p, const char *text, size_t len)
{
  const iso_model *m = iso_problem_model(p);
  const iso_design *d = iso_problem_design(p);
  if (!m)
    violation("ISO_OK without a model", NULL, text, len);

  iso_modal_work *w = iso_modal_work_new();
  if (!w)
    abort();
  iso_modes modes;
  (void)iso_modal_solve(w, m, &modes);
  iso_modal_work_free(w);

  if (d) {
    size_t n = iso_design_variable_count(d);
    double *x = malloc((n ? n : 1) * sizeof *x), *g = malloc((n ? n : 1) * sizeof *g);
    if (!x || !g)
      abort();
    for (size_t i = 0; i < n; i++)
      x[i] = iso_design_variable(d, i)->start;
    iso_objective *o = iso_objective_new(m, d, 0);
    if (!o)
      abort();
    static iso_evaluation ev; /* large: keep it off the stack */
    (void)iso_objective_eval(o, x, g, &ev);
    iso_objective_free(o);
    free(x);
    free(g);
  }

  /* Write back and re-load. */
  char *buf = NULL;
  size_t blen = 0;
  FILE *f = open_memstream(&buf, &blen);
  if (!f)
    abort();
  iso_status ws = iso_problem_write(f, m, d, NULL);
  if (fclose(f) != 0 || !buf)
    abort();
  if (ws != ISO_OK)
    violation("iso_problem_write failed", NULL, text, len);
  iso_problem *p2 = NULL;
  iso_diag diag2;
  memset(&diag2, 0, sizeof diag2);
  iso_status st2 = iso_problem_load_string("<rewritten>", buf, blen, &p2, &diag2);
  if (st2 != ISO_OK) {
    fprintf(stderr, "*** original input (%zu bytes):\n", len);
    fwrite(text, 1, len, stderr);
    fputc('\n', stderr);
    violation("written problem does not load again", &diag2, buf, blen);
  }
  compare_models(m, iso_problem_model(p2), buf, blen);
  compare_designs(d, iso_problem_design(p2), buf, blen);
  iso_problem_free(p2);
  free(buf);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  /* The loader takes (text, len) and must not read past len: give it an
   * exact-size heap copy so ASan sees any over-read. */
  char *text = malloc(size ? size : 1);
  if (!text)
    return 0;
  if (size)
    memcpy(text, data, size);
  iso_problem *p = (iso_problem *)(uintptr_t)1; /* must be overwritten */
  iso_diag diag;
  memset(&diag, 0x55, sizeof diag); /* garbage: the loader must fill it */
  iso_status st = iso_problem_load_string("fuzz.yaml", text, size, &p, &diag);
  if (st == ISO_OK) {
    if (!p || p == (iso_problem *)(uintptr_t)1)
      violation("ISO_OK without a problem", NULL, text, size);
    exercise(p, text, size);
    iso_problem_free(p);
  } else {
    if (p != NULL)
      violation("failure left *out non-NULL", &diag, text, size);
    if (strcmp(diag.file, "fuzz.yaml") != 0)
      violation("diagnostic file name not set", &diag, text, size);
    check_diag(st, &diag, text, size);
  }
  free(text);
  return 0;
}
