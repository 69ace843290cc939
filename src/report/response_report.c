/*
 * response_report.c - report.md and report.html of `isolayout response
 * FILE --out DIR` (isolayout/report.h), beside the response.json, CSVs and
 * pictures the command writes:
 *   report.md    per environment the CG values (GRMS for psd, peak G for
 *                shocks, amplitude G for sine, deflection for static) and
 *                each isolator's deflections, forces, sway and load as
 *                fractions of its limits (3 sigma for psd); the modes
 *   report.html  that text, the 3D view and modes, and each environment's
 *                curves (html_page.c)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "isolayout/objective.h"
#include "isolayout/problem.h"
#include "isolayout/report.h"
#include "report_int.h"

static void fraction(FILE *f, double x)
{
  if (isnan(x))
    fprintf(f, " - |");
  else
    fprintf(f, " %.1f %% |", 100 * x);
}

/* The forces into the structure beside the accelerations: each isolator's
 * in the model frame, the total force and moment about the CG. */
static void md_transmitted(FILE *f, const iso_model *m, const iso_environment *e,
                           const iso_env_result *r)
{
  iso_units u = iso_model_units(m);
  fprintf(f, "| into the structure | Fx | Fy | Fz | Mx | My | Mz |\n");
  fprintf(f, "|---|---:|---:|---:|---:|---:|---:|\n");
  for (size_t i = 0; i < r->n_iso; i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    fprintf(f, "| %s | %.4g | %.4g | %.4g | | | |\n", iso.name, r->iso[i].transmitted_model[0],
            r->iso[i].transmitted_model[1], r->iso[i].transmitted_model[2]);
  }
  fprintf(f, "| total |");
  for (int a = 0; a < 6; a++)
    fprintf(f, " %.4g |", r->transmitted[a]);
  fprintf(f, "\n\nForces into the structure (%s, model frame; the isolators' with the "
             "hysteretic part in sine and psd), %s; the total moment about the CG, %s-%s; "
             "largest isolator force %.4g %s, total force %.4g %s.\n\n",
          e->kind == ISO_ENV_PSD ? "RMS" : e->kind == ISO_ENV_STATIC ? "static" : "peak",
          iso_units_force(u), iso_units_force(u), iso_units_length(u), r->max_mount_force,
          iso_units_force(u), r->transmitted_force, iso_units_force(u));
}

static void md_environment(FILE *f, const iso_model *m, const iso_environment *e,
                           const iso_env_result *r)
{
  iso_units u = iso_model_units(m);
  fprintf(f, "## Environment %s (%s, %s input)\n\n", e->name, iso_env_kind_name(e->kind),
          r->input == ISO_INPUT_LOAD ? "load" : "base");
  fprintf(f, "| CG | x | y | z | rx | ry | rz |\n|---|---:|---:|---:|---:|---:|---:|\n| %s |",
          e->kind == ISO_ENV_PSD ? "GRMS" : e->kind == ISO_ENV_STATIC ? "deflection" : "peak G");
  for (int k = 0; k < 6; k++)
    fprintf(f, " %.5g |", r->cg[k]);
  fprintf(f, "\n\n| isolator | dx | dy | dz | fx | fy | fz | sway | load |\n");
  fprintf(f, "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (size_t i = 0; i < r->n_iso; i++) {
    iso_isolator iso;
    iso_model_get_isolator(m, i, &iso);
    fprintf(f, "| %s |", iso.name);
    for (int l = 0; l < 3; l++)
      fprintf(f, " %.4g |", r->iso[i].deflection[l]);
    for (int l = 0; l < 3; l++)
      fprintf(f, " %.4g |", r->iso[i].force[l]);
    fraction(f, r->iso[i].sway_fraction);
    fraction(f, r->iso[i].load_fraction);
    fprintf(f, "\n");
  }
  fprintf(f, "\nDeflections (%s) along each isolator's local axes, %s; forces in %s; sway and "
             "load as fractions of the sway space and rated load%s.\n\n",
          iso_units_length(u), e->kind == ISO_ENV_PSD ? "RMS" : e->kind == ISO_ENV_STATIC
                                                                    ? "static"
                                                                    : "peak",
          iso_units_force(u), e->kind == ISO_ENV_PSD ? " (3 sigma)" : "");
  md_transmitted(f, m, e, r);
}

iso_status iso_response_report_write(iso_outdir *od, const iso_response_report *in)
{
  if (!od || !in || !in->problem || !in->modes || !in->problem_path || !in->results)
    return ISO_EINVAL;
  const iso_problem *p = in->problem;
  const iso_model *m = iso_problem_model(p);
  size_t n = 0, n_env = iso_problem_environment_count(p);
  const iso_environment **env = calloc(n_env ? n_env : 1, sizeof *env);
  const iso_env_result **res = calloc(n_env ? n_env : 1, sizeof *res);
  char *md = NULL;
  size_t md_len = 0;
  FILE *f = env && res ? open_memstream(&md, &md_len) : NULL;
  iso_status st = ISO_ENOMEM;
  if (!f)
    goto done;
  iso_units u = iso_model_units(m);
  fprintf(f, "# isolayout response: %s\n\n", iso_model_name(m)[0] ? iso_model_name(m)
                                                                   : in->problem_path);
  fprintf(f, "Problem `%s`: %zu isolators, mass %g %s, units %s.\n\n", in->problem_path,
          iso_model_isolator_count(m), iso_model_mass(m), iso_units_mass(u), iso_units_name(u));
  for (size_t e = 0; e < n_env; e++) {
    if (in->only != (size_t)-1 && e != in->only)
      continue;
    env[n] = iso_problem_environment(p, e);
    res[n] = &in->results[e];
    md_environment(f, m, env[n], res[n]);
    n++;
  }
  int assign[6];
  iso_assign_modes(in->modes->ked, assign);
  fprintf(f, "## Modes\n\n");
  iso__report_md_modes(f, in->modes, assign);
  iso__report_md_tra(f, m, in->modes);
  if (fclose(f) != 0)
    goto done;
  if ((st = iso__report_text_write(od, "report.md", md, md_len)) != ISO_OK)
    goto done;
  char title[256];
  snprintf(title, sizeof title, "isolayout response: %s",
           iso_model_name(m)[0] ? iso_model_name(m) : in->problem_path);
  iso__html_page pg = {title, md, m, iso_problem_design(p), in->modes, assign, n, env, res, NULL, NULL};
  st = iso__html_page_write(od, "report.html", &pg);
done:
  free(md);
  free(env);
  free(res);
  return st;
}
