/*
 * sweep_columns.c - the columns of a sweep's results: the CSV header that
 * results.csv starts with and the journal is checked against.
 */
#include <stdio.h>

#include "isolayout/sweep.h"
#include "sweep_int.h"
#include "text_int.h"

static const char *const cg_names[6] = {"cg_x", "cg_y", "cg_z", "cg_rx", "cg_ry", "cg_rz"};

/* The header row into b (see the column list at the top). */
static void build_header(const iso_sweep *s, iso_sbuf *b)
{
  const iso_problem *p = iso_sweep_base(s);
  const iso_design *d = iso_problem_design(p);
  iso_sweep_action act = iso_sweep_get_action(s);
  char name[512];
  iso__sb_puts(b, "case,outcome,reason");
  for (size_t c = 0; c < iso_sweep_column_count(s); c++) {
    snprintf(name, sizeof name, "%s", iso_sweep_column_name(s, c));
    iso__clean_text(name);
    iso__sb_putc(b, ',');
    iso__sb_csv_text(b, name);
  }
  unsigned out = iso__sweep_outputs(s);
  if (out & ISO__SWEEP_OUT_FREQUENCIES)
    iso__sb_puts(b, ",f1,f2,f3,f4,f5,f6");
  if (out & ISO__SWEEP_OUT_OBJECTIVE)
    iso__sb_puts(b, ",objective");
  if (out & ISO__SWEEP_OUT_GOALS)
    iso__sb_puts(b, ",goals_met,goals");
  if (act == ISO_SWEEP_OPTIMIZE && d && (out & ISO__SWEEP_OUT_VARIABLES)) {
    iso__sb_puts(b, ",evaluations");
    for (size_t v = 0; v < iso_design_variable_count(d); v++) {
      snprintf(name, sizeof name, "best.%s", iso_design_variable(d, v)->name);
      iso__clean_text(name);
      iso__sb_putc(b, ',');
      iso__sb_csv_text(b, name);
    }
  }
  if (act == ISO_SWEEP_RESPONSE)
    for (size_t e = 0; e < iso_problem_environment_count(p); e++) {
      const char *en = iso_problem_environment(p, e)->name;
      static const char *const what[2] = {"max_sway", "max_load"};
      for (int k = 0; k < 8; k++) {
        snprintf(name, sizeof name, "%s.%s", en, k < 2 ? what[k] : cg_names[k - 2]);
        iso__clean_text(name);
        iso__sb_putc(b, ',');
        iso__sb_csv_text(b, name);
      }
    }
}

char *iso__sweep_csv_header(const iso_sweep *s)
{
  iso_sbuf b = {0};
  build_header(s, &b);
  if (b.oom) {
    iso__sb_free(&b);
    return NULL;
  }
  return b.p;
}
