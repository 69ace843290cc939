/*
 * consumer.c - a program outside the tree that uses an installed isolayout:
 * loads the seed's Example 1 (argv[1], problems/seed_example1.yaml), solves
 * its modes and checks the first frequency against the seed's printed
 * 31.00 Hz (tests/test_modal.c, ex1_f), and that the headers and the
 * library it runs with carry the same version.  Built by
 * scripts/package-check.sh through find_package (cmake/) and through
 * pkg-config (pkgconfig/).  Exit 0 when every check holds.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <isolayout.h>

int main(int argc, char **argv)
{
  if (argc != 2) {
    fprintf(stderr, "usage: %s seed_example1.yaml\n", argv[0]);
    return 2;
  }
  if (strcmp(iso_version(), ISO_VERSION_STRING) != 0) {
    fprintf(stderr, "version: headers %s, library %s\n", ISO_VERSION_STRING, iso_version());
    return 1;
  }
  iso_problem *p = NULL;
  iso_diag diag;
  iso_status st = iso_problem_load(argv[1], &p, &diag);
  if (st != ISO_OK) {
    fprintf(stderr, "%s:%d:%d: %s\n", diag.file, diag.line, diag.column, diag.message);
    return 1;
  }
  iso_modal_work *w = iso_modal_work_new();
  iso_modes modes;
  st = w ? iso_modal_solve(w, iso_problem_model(p), &modes) : ISO_ENOMEM;
  iso_modal_work_free(w);
  iso_problem_free(p);
  if (st != ISO_OK) {
    fprintf(stderr, "modal solve: %s\n", iso_strerror(st));
    return 1;
  }
  /* The seed prints 4 significant digits. */
  double f1 = modes.freq_hz[0], want = 31.00;
  int ok = fabs(f1 - want) <= 0.005;
  printf("isolayout %s: Example 1 first frequency %.4f Hz (seed: %.2f) %s\n", iso_version(), f1,
         want, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
