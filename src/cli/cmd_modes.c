/*
 * cmd_modes.c - `isolayout modes` and `isolayout check`.
 * `modes FILE --out DIR` also writes DIR/report.md, layout.svg and
 * report.html (iso_modes_report_write, isolayout/report.h), DIR taken as
 * every command takes its directory (docs/outputs.md).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "isolayout/report.h"

/* v with prec decimals in width columns, or in %g form (width - 5
 * significant digits) once the fixed form would not fit: a frequency of
 * 1e27 Hz is not printed as 28 digits.  The solve's results are finite. */
static const char *fixed(char *buf, size_t n, double v, int width, int prec)
{
  if (fabs(v) < pow(10.0, width - prec - 2))
    snprintf(buf, n, "%*.*f", width, prec, v);
  else
    snprintf(buf, n, "%*.*g", width, width - 5, v);
  return buf;
}

/* One row, with entries below 1e-12 of the row's largest shown as 0: they
 * are rounding of an exact zero, and printing them hides the pattern. */
static void printf_row(const double *v, int prec)
{
  double big = 0;
  for (int k = 0; k < 6; k++)
    if (fabs(v[k]) > big)
      big = fabs(v[k]);
  for (int k = 0; k < 6; k++)
    printf(" %12.*g", prec, fabs(v[k]) <= 1e-12 * big ? 0.0 : v[k]);
  printf("\n");
}

static void print_matrix(const char *title, const double A[6][6])
{
  printf("%s\n", title);
  printf("%8s", "");
  for (int k = 0; k < 6; k++)
    printf(" %13s", iso_dof_name(k));
  printf("\n");
  for (int i = 0; i < 6; i++) {
    printf("%8s", iso_dof_name(i));
    printf_row(A[i], 6);
  }
  printf("\n");
}

static void print_rows(const char *title, const double A[6][6], int prec)
{
  printf("%s\n", title);
  printf("%6s", "mode");
  for (int k = 0; k < 6; k++)
    printf(" %12s", iso_dof_name(k));
  printf("\n");
  for (int j = 0; j < 6; j++) {
    printf("%6d", j + 1);
    printf_row(A[j], prec);
  }
  printf("\n");
}

/* The one-to-one mode -> DOF assignment (the optimizer's, iso_assign_modes:
 * the largest total KED share) and whether the dominant DOFs repeat (two
 * modes led by the same DOF, so the assignment differs from them). */
typedef struct assignment {
  int dof[6];     /* mode j -> its assigned DOF */
  int repeats;    /* some dominant DOF leads more than one mode */
} assignment;

static void assign(const iso_modes *r, assignment *a)
{
  iso_assign_modes(r->ked, a->dof);
  a->repeats = 0;
  for (int j = 0; j < 6; j++)
    for (int k = j + 1; k < 6; k++)
      if (r->dominant_dof[j] == r->dominant_dof[k])
        a->repeats = 1;
}

static void print_repeats(const iso_modes *r, const assignment *a)
{
  if (!a->repeats) {
    printf("\nThe dominant DOFs are distinct: each mode is assigned its dominant DOF.\n");
    return;
  }
  printf("\nThe dominant DOFs repeat:");
  for (int k = 0; k < 6; k++) {
    int n = 0;
    for (int j = 0; j < 6; j++)
      n += r->dominant_dof[j] == k;
    if (n < 2)
      continue;
    printf(" %s leads modes", iso_dof_name(k));
    for (int j = 0; j < 6; j++)
      if (r->dominant_dof[j] == k)
        printf(" %d", j + 1);
    printf(";");
  }
  printf("\nOne-to-one assignment (largest total kinetic-energy share; the optimizer's):");
  for (int j = 0; j < 6; j++)
    printf(" %d:%s", j + 1, iso_dof_name(a->dof[j]));
  printf(".\n");
}

/* The torque roll axis, the roll mode and the elastic centre
 * (isolayout/frames.h).  has_tra: the model has a crank axis. */
typedef struct body_axes {
  int has_tra;
  double crank[3], tra[3], angle_deg;
  int roll_mode, roll_dof; /* the mode assigned to rotation about the TRA */
  double roll_share;       /* its KED share of that rotation */
  int has_ec;              /* iso_elastic_centre() located a point */
  double ec[3], ec_residual;
} body_axes;

static void find_body_axes(const iso_model *m, const iso_modes *r, body_axes *b)
{
  memset(b, 0, sizeof *b);
  iso_frame f = {ISO_FRAME_TRA, {{0}}, 0, {0, 0, 0}};
  iso_frame_map map;
  if (iso_model_tra(m, b->tra, &b->angle_deg) == ISO_OK &&
      iso_frame_resolve(m, &f, &map) == ISO_OK) {
    double ked[6][6];
    int a[6];
    iso_model_get_crank_axis(m, b->crank);
    iso_modes_ked_frame(r, &map, ked);
    iso_assign_modes((const double(*)[6])ked, a);
    b->has_tra = 1;
    b->roll_dof = map.roll_dof;
    for (int j = 0; j < 6; j++)
      if (a[j] == map.roll_dof) {
        b->roll_mode = j;
        b->roll_share = ked[j][map.roll_dof];
      }
  }
  double cg[3];
  iso_model_get_cg(m, cg);
  b->has_ec = iso_elastic_centre(r->stiffness, cg, b->ec, &b->ec_residual) == ISO_OK;
}

static void print_body_axes(const iso_model *m, const iso_modes *r, const body_axes *b)
{
  const char *len = iso_units_length(iso_model_units(m));
  if (b->has_tra) {
    printf("\nTorque roll axis: [%.6f, %.6f, %.6f], %.4g deg from the crank axis "
           "[%.6f, %.6f, %.6f]\n",
           b->tra[0], b->tra[1], b->tra[2], b->angle_deg, b->crank[0], b->crank[1],
           b->crank[2]);
    printf("Roll mode: mode %d at %.4f Hz (assigned to %s in the tra frame), %.2f %% of its "
           "kinetic energy in rotation about the TRA\n",
           b->roll_mode + 1, r->freq_hz[b->roll_mode], iso_dof_name(b->roll_dof),
           100.0 * b->roll_share);
  }
  if (b->has_ec && b->ec_residual <= ISO_ELASTIC_CENTRE_TOLERANCE)
    printf("\nElastic centre: (%.6g, %.6g, %.6g) %s (residual %.2e)\n", b->ec[0], b->ec[1],
           b->ec[2], len, b->ec_residual);
  else if (b->has_ec)
    printf("\nElastic centre: none (no point decouples translation from rotation; the "
           "nearest, (%.6g, %.6g, %.6g) %s, leaves a residual coupling of %.3g)\n",
           b->ec[0], b->ec[1], b->ec[2], len, b->ec_residual);
  else
    printf("\nElastic centre: none (the translational stiffness is singular)\n");
}

/* The KED table in a frame other than the model's. */
static void print_frame_table(const iso_modes *r, const iso_frame_map *map, const char *name)
{
  double ked[6][6];
  int a[6];
  char b[40];
  iso_modes_ked_frame(r, map, ked);
  iso_assign_modes((const double(*)[6])ked, a);
  printf("\nKinetic energy distribution in the %s frame (axes x [%.6f, %.6f, %.6f], y [%.6f, "
         "%.6f, %.6f], z [%.6f, %.6f, %.6f]; origin (%.6g, %.6g, %.6g))\n",
         name, map->axes[0][0], map->axes[0][1], map->axes[0][2], map->axes[1][0],
         map->axes[1][1], map->axes[1][2], map->axes[2][0], map->axes[2][1], map->axes[2][2],
         map->origin[0], map->origin[1], map->origin[2]);
  printf("%6s %10s", "mode", "f (Hz)");
  for (int k = 0; k < 6; k++)
    printf(" %8s", iso_dof_name(k));
  printf(" %9s\n", "assigned");
  for (int j = 0; j < 6; j++) {
    printf("%6d %s", j + 1, fixed(b, sizeof b, r->freq_hz[j], 10, 4));
    for (int k = 0; k < 6; k++)
      printf(" %s", fixed(b, sizeof b, fabs(ked[j][k]) < 5e-5 ? 0.0 : 100.0 * ked[j][k], 8, 2));
    printf(" %9s\n", iso_dof_name(a[j]));
  }
}

static void print_listing(const iso_model *m, const iso_modes *r, const iso_frame_map *fm,
                          const char *frame_name)
{
  iso_units u = iso_model_units(m);
  const char *len = iso_units_length(u), *frc = iso_units_force(u);
  printf("isolayout modes: %s\n", iso_model_name(m)[0] ? iso_model_name(m) : "(unnamed)");
  printf("units %s; %zu isolators; mass %.6g %s", iso_units_name(u),
         iso_model_isolator_count(m), iso_model_mass(m), iso_units_mass(u));
  if (u != ISO_UNITS_SI)
    printf(" (%s divisor %.6g)", u == ISO_UNITS_IN_LBF ? "gravity" : "mass", iso_model_gravity(m));
  printf("\n\n");
  char title[160];
  snprintf(title, sizeof title,
           "Mass matrix (%s; rotational terms %s %s^2)", iso_units_mass_consistent(u),
           iso_units_mass_consistent(u), len);
  print_matrix(title, r->mass);
  snprintf(title, sizeof title,
           "Stiffness matrix (%s/%s; coupling terms %s/rad; rotational terms %s %s/rad)",
           frc, len, frc, frc, len);
  print_matrix(title, r->stiffness);

  printf("Eigenvalues (rad/s)^2 and natural frequencies\n");
  printf("%6s %14s %12s\n", "mode", "lambda", "f (Hz)");
  char b[40];
  for (int j = 0; j < 6; j++)
    printf("%6d %14.6g %s\n", j + 1, r->lambda[j], fixed(b, sizeof b, r->freq_hz[j], 12, 4));
  printf("\n");
  print_rows("Mode shapes (rows are modes; mass-normalized, largest entry positive;\n"
             "entries below 1e-12 of a row's largest are printed as 0)",
             r->shape, 4);
  print_rows("Participation factors Gamma = phi^T M e_k (consistent units)", r->participation,
             4);
  snprintf(title, sizeof title,
           "Effective modal mass (%s; rotations %s %s^2)", iso_units_mass(u), iso_units_mass(u),
           len);
  print_rows(title, r->effective_mass, 5);
  printf("%6s", "total");
  for (int k = 0; k < 6; k++)
    printf(" %12.5g", r->effective_mass_total[k]);
  printf("\n%6s", "body");
  double J[3][3];
  iso_model_get_inertia(m, J);
  for (int k = 0; k < 6; k++)
    printf(" %12.5g", k < 3 ? iso_model_mass(m) : J[k - 3][k - 3]);
  printf("\n\n");

  printf("Kinetic energy distribution (percent of each mode's energy by DOF)\n");
  printf("%6s %10s", "mode", "f (Hz)");
  for (int k = 0; k < 6; k++)
    printf(" %8s", iso_dof_name(k));
  printf(" %9s %9s\n", "dominant", "assigned");
  assignment asg;
  assign(r, &asg);
  for (int j = 0; j < 6; j++) {
    printf("%6d %s", j + 1, fixed(b, sizeof b, r->freq_hz[j], 10, 4));
    for (int k = 0; k < 6; k++)
      printf(" %s", fixed(b, sizeof b, fabs(r->ked[j][k]) < 5e-5 ? 0.0 : 100.0 * r->ked[j][k],
                          8, 2));
    printf(" %9s %9s\n", iso_dof_name(r->dominant_dof[j]), iso_dof_name(asg.dof[j]));
  }
  print_repeats(r, &asg);
  if (fm)
    print_frame_table(r, fm, frame_name);
  body_axes ba;
  find_body_axes(m, r, &ba);
  print_body_axes(m, r, &ba);
  printf("\nCheck: max |K phi - lambda M phi| / scale = %.2e\n", iso_modes_residual(r));
}

static void json_body_axes(const iso_model *m, const iso_modes *r, const iso_frame_map *fm,
                           const char *frame_name)
{
  body_axes b;
  find_body_axes(m, r, &b);
  /* Keys left out rather than null: null is the writer's NaN. */
  if (b.has_tra) {
    printf(", \"crank_axis\": ");
    cli_json_array(stdout, b.crank, 3);
    printf(", \"tra\": {\"axis\": ");
    cli_json_array(stdout, b.tra, 3);
    printf(", \"angle_deg\": ");
    cli_json_number(stdout, b.angle_deg);
    printf(", \"roll_mode\": %d, \"roll_dof\": \"%s\", \"roll_share\": ", b.roll_mode + 1,
           iso_dof_name(b.roll_dof));
    cli_json_number(stdout, b.roll_share);
    printf("}");
  }
  printf(", \"elastic_centre\": ");
  if (b.has_ec) {
    printf("{\"exists\": %s, \"point\": ",
           b.ec_residual <= ISO_ELASTIC_CENTRE_TOLERANCE ? "true" : "false");
    cli_json_array(stdout, b.ec, 3);
    printf(", \"residual\": ");
    cli_json_number(stdout, b.ec_residual);
    printf("}");
  } else
    printf("{\"exists\": false}");
  if (!fm)
    return;
  double ked[6][6];
  int a[6];
  iso_modes_ked_frame(r, fm, ked);
  iso_assign_modes((const double(*)[6])ked, a);
  int builtin = !strcmp(frame_name, "model") || !strcmp(frame_name, "principal") ||
                !strcmp(frame_name, "tra");
  printf(", \"frame\": {\"kind\": \"%s\"", builtin ? frame_name : "axes");
  if (!builtin) {
    printf(", \"name\": ");
    cli_json_string(stdout, frame_name);
  }
  printf(", \"axes\": [");
  for (int i = 0; i < 3; i++) {
    printf(i ? ", " : "");
    cli_json_array(stdout, fm->axes[i], 3);
  }
  printf("], \"origin\": ");
  cli_json_array(stdout, fm->origin, 3);
  printf(", \"kinetic_energy\": [");
  for (int j = 0; j < 6; j++) {
    printf(j ? ", " : "");
    cli_json_array(stdout, ked[j], 6);
  }
  printf("], \"assignment\": [");
  for (int j = 0; j < 6; j++)
    printf("%s\"%s\"", j ? ", " : "", iso_dof_name(a[j]));
  printf("]}");
}

static void print_json(const iso_model *m, const iso_modes *r, const iso_sanity *san,
                       const iso_frame_map *fm, const char *frame_name)
{
  assignment asg;
  assign(r, &asg);
  iso_units u = iso_model_units(m);
  printf("{\"name\": ");
  cli_json_string(stdout, iso_model_name(m));
  printf(", \"units\": ");
  cli_json_string(stdout, iso_units_name(u));
  printf(", \"mass_units\": ");
  cli_json_string(stdout, iso_units_mass_consistent(u));
  printf(", \"dofs\": [\"x\", \"y\", \"z\", \"rx\", \"ry\", \"rz\"]");
  printf(", \"mass_matrix\": [");
  for (int i = 0; i < 6; i++) {
    printf(i ? ", " : "");
    cli_json_array(stdout, r->mass[i], 6);
  }
  printf("], \"stiffness_matrix\": [");
  for (int i = 0; i < 6; i++) {
    printf(i ? ", " : "");
    cli_json_array(stdout, r->stiffness[i], 6);
  }
  printf("], \"eigenvalues\": ");
  cli_json_array(stdout, r->lambda, 6);
  printf(", \"frequencies_hz\": ");
  cli_json_array(stdout, r->freq_hz, 6);
  printf(", \"rigid_body_modes\": %d", r->n_rigid);
  printf(", \"effective_mass_total\": ");
  cli_json_array(stdout, r->effective_mass_total, 6);
  printf(", \"modes\": [");
  for (int j = 0; j < 6; j++) {
    printf("%s{\"frequency_hz\": ", j ? ", " : "");
    cli_json_number(stdout, r->freq_hz[j]);
    printf(", \"shape\": ");
    cli_json_array(stdout, r->shape[j], 6);
    printf(", \"participation\": ");
    cli_json_array(stdout, r->participation[j], 6);
    printf(", \"effective_mass\": ");
    cli_json_array(stdout, r->effective_mass[j], 6);
    printf(", \"kinetic_energy\": ");
    cli_json_array(stdout, r->ked[j], 6);
    printf(", \"dominant_dof\": \"%s\", \"assigned_dof\": \"%s\"}",
           iso_dof_name(r->dominant_dof[j]), iso_dof_name(asg.dof[j]));
  }
  printf("], \"assignment\": [");
  for (int j = 0; j < 6; j++)
    printf("%s\"%s\"", j ? ", " : "", iso_dof_name(asg.dof[j]));
  printf("], \"dominant_dofs_repeat\": %s", asg.repeats ? "true" : "false");
  printf(", \"residual\": ");
  cli_json_number(stdout, iso_modes_residual(r));
  json_body_axes(m, r, fm, frame_name);
  cli_json_warnings(stdout, san);
  printf("}\n");
}

/* Solves the model, reporting failures; returns a CLI status. */
static int solve(const char *path, const iso_model *m, iso_modes *r)
{
  iso_modal_work *w = iso_modal_work_new();
  if (!w) {
    fprintf(stderr, "isolayout: error: out of memory\n");
    return CLI_FAILED;
  }
  iso_status st = iso_modal_solve(w, m, r);
  iso_modal_work_free(w);
  if (st) {
    /* The loader solved the file's layout already (a body out of scale is
     * refused there, at its line); this is the library's own verdict. */
    fprintf(stderr, "%s:1:1: error: modal solution failed: %s\n", path, iso_strerror(st));
    return st == ISO_EMASS || st == ISO_ERANGE ? CLI_BAD_INPUT : CLI_FAILED;
  }
  cli_warn_rigid(path, r);
  return CLI_OK;
}

static void report_warning(void *user, const char *message)
{
  (void)user;
  fprintf(stderr, "isolayout modes: warning: %s\n", message);
}

/* DIR/report.md, layout.svg, report.html; a CLI status. */
static int write_report(const char *path, const char *dir, unsigned flags, const iso_problem *p,
                        const iso_modes *r)
{
  iso_outdir *od = NULL;
  int rc = cli_open_outdir("modes", dir, flags, &od);
  if (rc != CLI_OK)
    return rc;
  iso_modes_report in = {path, p, r, report_warning, NULL};
  iso_status st = iso_modes_report_write(od, &in);
  if (st != ISO_OK)
    fprintf(stderr, "isolayout modes: error: %s\n",
            st == ISO_EIO ? iso_outdir_message(od) : iso_strerror(st));
  int closed = cli_close_outdir("modes", od, st == ISO_OK);
  return st != ISO_OK || closed != CLI_OK ? CLI_FAILED : CLI_OK;
}

/* --frame NAME: a built-in frame or one of the file's frames: section,
 * resolved on its body.  A CLI status (bad input for an unknown name or a
 * tra frame without a crank axis). */
static int resolve_frame(const char *path, const iso_problem *p, const char *name,
                         iso_frame_map *map)
{
  iso_frame f;
  if (iso_problem_find_frame(p, name, &f) != ISO_OK) {
    fprintf(stderr, "%s:1:1: error: unknown frame '%s' (model, principal, tra", path, name);
    for (size_t i = 0; i < iso_problem_frame_count(p); i++)
      fprintf(stderr, ", %s", iso_problem_frame_name(p, i));
    fprintf(stderr, "%s)\n", iso_problem_frame_count(p) ? "" : "; the file has no frames: section");
    return CLI_BAD_INPUT;
  }
  if (iso_frame_resolve(iso_problem_model(p), &f, map) != ISO_OK) {
    fprintf(stderr, "%s:1:1: error: --frame tra needs body.crank_axis in the file\n", path);
    return CLI_BAD_INPUT;
  }
  return CLI_OK;
}

int cmd_modes(int argc, char **argv)
{
  const char *path = NULL, *out = NULL, *frame_name = NULL;
  int json = 0;
  unsigned flags = ISO_OUTDIR_REPLACE;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--json"))
      json = 1;
    else if (!strcmp(argv[i], "--force"))
      flags |= ISO_OUTDIR_FORCE;
    else if (!strcmp(argv[i], "--restart"))
      flags |= ISO_OUTDIR_RESTART;
    else if (!strcmp(argv[i], "--out")) {
      if (++i == argc)
        return cli_usage_error("modes", "--out needs a value");
      out = argv[i];
    } else if (!strcmp(argv[i], "--frame")) {
      if (++i == argc)
        return cli_usage_error("modes", "--frame needs a value (model, principal, tra or a "
                                        "name of the file's frames:)");
      frame_name = argv[i];
    } else if (argv[i][0] == '-' && argv[i][1])
      return cli_usage_error("modes", "unknown option '%s'", argv[i]);
    else if (path)
      return cli_usage_error("modes", "more than one FILE");
    else
      path = argv[i];
  }
  if (!path)
    return cli_usage_error("modes", "missing FILE");
  iso_problem *p = NULL;
  int load_rc = cli_load(path, &p);
  if (load_rc != CLI_OK)
    return load_rc;
  iso_modes r;
  iso_sanity san;
  int rc = solve(path, iso_problem_model(p), &r);
  iso_frame_map fmap, *fm = NULL;
  if (rc == CLI_OK && frame_name)
    rc = resolve_frame(path, p, frame_name, &fmap);
  if (rc == CLI_OK && frame_name)
    fm = &fmap;
  if (rc == CLI_OK) {
    cli_warn_sanity(path, iso_problem_model(p), &r, &san);
    if (json)
      print_json(iso_problem_model(p), &r, &san, fm, frame_name);
    else
      print_listing(iso_problem_model(p), &r, fm, frame_name);
    if (out)
      rc = write_report(path, out, flags, p, &r);
  }
  iso_problem_free(p);
  return rc;
}

int cmd_check(int argc, char **argv)
{
  if (argc != 2 || argv[1][0] == '-')
    return cli_usage_error("check", "usage: isolayout check FILE");
  iso_problem *p = NULL;
  int load_rc = cli_load(argv[1], &p);
  if (load_rc != CLI_OK)
    return load_rc;
  const iso_model *m = iso_problem_model(p);
  size_t n = iso_model_isolator_count(m);
  printf("%s: ok (%s, %zu isolator%s%s)\n", argv[1], iso_units_name(iso_model_units(m)), n,
         n == 1 ? "" : "s", iso_problem_design(p) ? ", with a design section" : "");
  iso_problem_free(p);
  return CLI_OK;
}
