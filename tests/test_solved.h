/*
 * test_solved.h - a problem loaded from text and its modes solved, for the
 * tests of the environments' forces (test_force_curve.c, test_sine_total.c).
 * Include after test.h.
 */
#ifndef ISOLAYOUT_TEST_SOLVED_H
#define ISOLAYOUT_TEST_SOLVED_H

#include "isolayout.h"

/* A coupled layout (offset CG, an inclined mount) with no damping section,
 * to be followed by its environments. */
#define COUPLED_UNDAMPED \
  "units: SI\n" \
  "body: {mass: 3.9, inertia: [0.027, 0.041, 0.05], cg: [0.013, -0.021, 0.034]}\n" \
  "isolators:\n" \
  "  - {name: A, position: [0.12, 0.085, -0.05], stiffness: [52000, 71000, 99000], " \
  "rotation: [12, 5, 30]}\n" \
  "  - {name: B, position: [0.11, -0.08, -0.04], stiffness: [61000, 83000, 127000]}\n" \
  "  - {name: C, position: [-0.13, 0.09, -0.06], stiffness: [47000, 66000, 118000]}\n" \
  "  - {name: D, position: [-0.1, -0.07, -0.05], stiffness: [58000, 90000, 131000]}\n"

typedef struct solved {
  iso_problem *p;
  iso_modes md;
  double zeta[6];
} solved;

/* The problem of text, its modes and damping ratios (0 without a damping
 * section); -1 (a failure noted) when it does not load or solve. */
static int solve_text(const char *text, solved *s)
{
  iso_diag diag;
  s->p = NULL;
  if (iso_problem_load_string("t.yaml", text, strlen(text), &s->p, &diag) != ISO_OK) {
    FAILF("load: %d:%d: %s", diag.line, diag.column, diag.message);
    return -1;
  }
  iso_modal_work *w = iso_modal_work_new();
  iso_status st = w ? iso_modal_solve(w, iso_problem_model(s->p), &s->md) : ISO_ENOMEM;
  iso_modal_work_free(w);
  if (iso_model_get_damping(iso_problem_model(s->p), s->zeta) != ISO_OK)
    memset(s->zeta, 0, sizeof s->zeta);
  if (st != ISO_OK) {
    FAILF("solve: %s", iso_strerror(st));
    iso_problem_free(s->p);
    return -1;
  }
  return 0;
}

#endif
