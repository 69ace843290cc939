/*
 * modes_report.c - the files of `isolayout modes FILE --out DIR`
 * (isolayout/report.h):
 *   DIR/report.md    the layout's modes: frequencies, assigned DOFs and KED
 *                    shares, mode shapes, effective masses (the tables of
 *                    optimize's report.md, iso__report_md_modes)
 *   DIR/layout.svg   the three views of the layout
 *   DIR/report.html  report.md's text, the 3D view, the modes animating,
 *                    the transmissibility curves when damped (html_page.c)
 * Modes are tied to DOFs by iso_assign_modes(), as the goals tie them.
 */
#include <stdio.h>
#include <stdlib.h>

#include "isolayout/objective.h"
#include "isolayout/problem.h"
#include "isolayout/report.h"
#include "report_int.h"

static void write_md(FILE *f, const char *path, const iso_model *m, const iso_modes *md,
                     const int assign[6])
{
  iso_units u = iso_model_units(m);
  fprintf(f, "# isolayout modes: %s\n\n", iso_model_name(m)[0] ? iso_model_name(m) : path);
  fprintf(f, "Problem `%s`: %zu isolators, mass %g %s, units %s.\n\n", path,
          iso_model_isolator_count(m), iso_model_mass(m), iso_units_mass(u), iso_units_name(u));
  if (md->n_rigid > 0)
    fprintf(f, "**%d rigid-body mode%s at 0 Hz**: the isolators leave %s unrestrained.\n\n",
            md->n_rigid, md->n_rigid > 1 ? "s" : "",
            md->n_rigid > 1 ? "some degrees of freedom" : "a degree of freedom");
  fprintf(f, "## Isolators\n\n| isolator | x | y | z | kx | ky | kz | rotation (deg) |\n");
  fprintf(f, "|---|---:|---:|---:|---:|---:|---:|---|\n");
  for (size_t i = 0; i < iso_model_isolator_count(m); i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    fprintf(f, "| %s | %g | %g | %g | %g | %g | %g | %g, %g, %g |\n", iso.name, iso.position[0],
            iso.position[1], iso.position[2], iso.stiffness[0], iso.stiffness[1],
            iso.stiffness[2], iso.rotation_deg[0], iso.rotation_deg[1], iso.rotation_deg[2]);
  }
  fprintf(f, "\nPositions in %s, stiffnesses in %s/%s along each isolator's local axes.\n\n",
          iso_units_length(u), iso_units_force(u), iso_units_length(u));
  fprintf(f, "## Modes\n\n");
  iso__report_md_modes(f, md, assign);
  iso__report_md_tra(f, m, md);
  fprintf(f, "## Pictures\n\n![layout](layout.svg)\n\n");
}

iso_status iso_modes_report_write(iso_outdir *od, const iso_modes_report *in)
{
  if (!od || !in || !in->problem || !in->modes || !in->problem_path)
    return ISO_EINVAL;
  const iso_model *m = iso_problem_model(in->problem);
  int assign[6];
  iso_assign_modes(in->modes->ked, assign);
  char pic[ISO_OUTDIR_PATH_MAX + ISO_OUTDIR_NAME_MAX + 2];
  if (iso_outdir_claim(od, "layout.svg", pic, sizeof pic) != ISO_OK) {
    if (in->warn)
      in->warn(in->warn_user, "could not draw layout.svg");
  } else if (iso_plot_layout(pic, m, iso_problem_design(in->problem)) != ISO_OK && in->warn) {
    in->warn(in->warn_user, "could not draw layout.svg");
  }
  char *md = NULL;
  size_t n = 0;
  FILE *f = open_memstream(&md, &n);
  if (!f)
    return ISO_ENOMEM;
  write_md(f, in->problem_path, m, in->modes, assign);
  if (fclose(f) != 0) {
    free(md);
    return ISO_ENOMEM;
  }
  iso_status st = iso__report_text_write(od, "report.md", md, n);
  if (st == ISO_OK) {
    char title[256];
    const char *name = iso_model_name(m);
    snprintf(title, sizeof title, "isolayout modes: %s", name[0] ? name : in->problem_path);
    iso__html_page pg = {title,     md,     m, iso_problem_design(in->problem), in->modes, assign,
                         0,         NULL,   NULL, NULL, NULL};
    st = iso__html_page_write(od, "report.html", &pg);
  }
  free(md);
  return st;
}
