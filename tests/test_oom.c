/*
 * test_oom.c - allocation-failure loops (libuv test-loop-oom.c, SQLite
 * test_malloc.c): for k = 1, 2, ... the k-th allocation the library makes
 * during one operation fails, until a run makes fewer than k allocations
 * and completes.  Every run that met a failure must return ISO_ENOMEM
 * (an operation documented to carry on without the memory, noted per
 * case, may return ISO_OK), free everything it took (LeakSanitizer in the
 * sanitizer build checks at exit) and never crash.
 *
 * The program is linked with -Wl,--wrap=malloc,--wrap=calloc,
 * --wrap=realloc,--wrap=strdup,--wrap=strndup (tests/oom.cmake): the
 * wrappers below see the calls made by the library's objects (linked
 * statically, isolayout_internal) and by this file, never the ones made
 * inside libc, libyaml, NLopt, LAPACK or PLplot, so the count is the
 * library's own and each run is the same (the sweep's worker threads take
 * their allocations in their own order: there the k-th is whichever comes
 * k-th).  The CLI-level loop, which also fails the dependencies'
 * allocations, is scripts/oom-cli.sh.
 *
 * One case per operation: load (a problem with a design, environments and
 * a recorded time history in a CSV file), modal (workspace and solve),
 * optimize (a short search), response (every environment's analysis),
 * sweep (load a sweep file, run 3 cases on one thread, write the report).
 */
#include <errno.h>
#include <execinfo.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout.h"
#include "test.h"

/* ---- the counting allocator ---------------------------------------------- */

void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);
char *__real_strdup(const char *s);
char *__real_strndup(const char *s, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t k, size_t n);
void *__wrap_realloc(void *p, size_t n);
char *__wrap_strdup(const char *s);
char *__wrap_strndup(const char *s, size_t n);

static atomic_long oom_count;    /* allocations seen while armed */
static atomic_long oom_fail_at;  /* 0: none fails; k: the k-th fails */
static atomic_long oom_failed;   /* failures injected */

static int oom_fail_now(void)
{
  long k = atomic_load(&oom_fail_at);
  if (k <= 0)
    return 0;
  if (atomic_fetch_add(&oom_count, 1) + 1 != k)
    return 0;
  atomic_fetch_add(&oom_failed, 1);
  errno = ENOMEM; /* as the C library's allocator does */
  /* OOM_TRACE=1: where each injected failure is (build with -rdynamic or
   * read the addresses with addr2line). */
  if (getenv("OOM_TRACE")) {
    void *frames[16];
    fprintf(stderr, "-- allocation %ld fails:\n", k);
    backtrace_symbols_fd(frames, backtrace(frames, 16), 2);
  }
  return 1;
}

void *__wrap_malloc(size_t n) { return oom_fail_now() ? NULL : __real_malloc(n); }
void *__wrap_calloc(size_t k, size_t n) { return oom_fail_now() ? NULL : __real_calloc(k, n); }
void *__wrap_realloc(void *p, size_t n) { return oom_fail_now() ? NULL : __real_realloc(p, n); }
char *__wrap_strdup(const char *s) { return oom_fail_now() ? NULL : __real_strdup(s); }
char *__wrap_strndup(const char *s, size_t n)
{
  return oom_fail_now() ? NULL : __real_strndup(s, n);
}

static void oom_arm(long k)
{
  atomic_store(&oom_count, 0);
  atomic_store(&oom_failed, 0);
  atomic_store(&oom_fail_at, k);
}

static char oom_message[1100]; /* the last failure's diagnostic, if any */

static void oom_disarm(void) { atomic_store(&oom_fail_at, 0); }

/* The loop: op(ctx) runs one operation with the allocator armed and
 * returns its status.  ok_after_failure: the operation may absorb a
 * failure (ISO_OK after one was injected).  Returns the k that completed. */
static long oom_loop(const char *what, iso_status (*op)(void *ctx), void *ctx,
                     int ok_after_failure)
{
  long enomem = 0, absorbed = 0;
  for (long k = 1; k < 1000000; k++) {
    oom_arm(k);
    oom_message[0] = 0;
    iso_status st = op(ctx);
    oom_disarm();
    long failed = atomic_load(&oom_failed);
    if (!failed) {
      if (st != ISO_OK)
        FAILF("%s: without a failure the operation returns %s", what, iso_status_name(st));
      printf("%s: %ld allocations; %ld runs returned ISO_ENOMEM, %ld absorbed the failure\n",
             what, k - 1, enomem, absorbed);
      return k;
    }
    if (st == ISO_ENOMEM) {
      enomem++;
    } else if (st == ISO_OK && ok_after_failure) {
      absorbed++;
    } else {
      FAILF("%s: allocation %ld failed and the operation returned %s (want ISO_ENOMEM) %s", what,
            k, iso_status_name(st), oom_message);
      return k;
    }
  }
  FAILF("%s: no run completed", what);
  return 0;
}

/* ---- operations ---------------------------------------------------------- */

#define ENV_PROBLEM ISO_SOURCE_DIR "/problems/avionics_environments.yaml"
#define BAND_PROBLEM ISO_SOURCE_DIR "/problems/seed_band_study.yaml"

static iso_problem *load_or_fail(const char *path)
{
  iso_problem *p = NULL;
  iso_diag d;
  if (iso_problem_load(path, &p, &d) != ISO_OK)
    FAILF("%s does not load: %s:%d:%d: %s", path, d.file, d.line, d.column, d.message);
  return p;
}

static iso_status op_load(void *ctx)
{
  (void)ctx;
  iso_problem *p = NULL;
  iso_diag d;
  iso_status st = iso_problem_load(ENV_PROBLEM, &p, &d);
  if (st != ISO_OK)
    snprintf(oom_message, sizeof oom_message, "%d:%d: %s", d.line, d.column, d.message);
  if (st == ISO_OK && iso_problem_environment_count(p) == 0)
    st = ISO_EBUG;
  if (st != ISO_OK && p)
    st = ISO_EBUG; /* *out must stay NULL on failure */
  iso_problem_free(p);
  return st;
}

static iso_status op_modal(void *ctx)
{
  const iso_model *m = ctx;
  iso_modal_work *w = iso_modal_work_new();
  if (!w)
    return ISO_ENOMEM;
  iso_modes md;
  iso_status st = iso_modal_solve(w, m, &md);
  iso_modal_work_free(w);
  return st;
}

static iso_status op_optimize(void *ctx)
{
  const iso_problem *p = ctx;
  const iso_design *d = iso_problem_design(p);
  iso_optimize_options o;
  memset(&o, 0, sizeof o);
  o.settings = *iso_design_settings(d);
  o.settings.max_evaluations = 60;
  iso_optimize_result res;
  memset(&res, 0, sizeof res);
  iso_status st = iso_optimize(iso_problem_model(p), d, &o, &res);
  iso_optimize_result_free(&res);
  return st;
}

static iso_status op_response(void *ctx)
{
  const iso_problem *p = ctx;
  const iso_model *m = iso_problem_model(p);
  double zeta[6] = {0};
  iso_status st = iso_model_get_damping(m, zeta);
  if (st == ISO_ENOTFOUND) /* undamped: as `isolayout response` */
    st = ISO_OK;
  if (st != ISO_OK)
    return st;
  iso_modal_work *w = iso_modal_work_new();
  if (!w)
    return ISO_ENOMEM;
  iso_modes md;
  st = iso_modal_solve(w, m, &md);
  iso_modal_work_free(w);
  const double at[1][3] = {{0.05, 0.02, 0.03}};
  for (size_t e = 0; st == ISO_OK && e < iso_problem_environment_count(p); e++) {
    iso_env_result res;
    memset(&res, 0, sizeof res);
    st = iso_env_analyze(m, &md, zeta, iso_problem_environment(p, e), at, 1, &res);
    if (st == ISO_OK)
      iso_env_result_free(&res);
  }
  return st;
}

typedef struct sweep_ctx {
  char file[1024];
  char dir[1024];
} sweep_ctx;

static iso_status op_sweep(void *ctx)
{
  const sweep_ctx *c = ctx;
  iso_sweep *s = NULL;
  iso_diag d;
  iso_status st = iso_sweep_load(c->file, &s, &d);
  if (st != ISO_OK) {
    snprintf(oom_message, sizeof oom_message, "%d:%d: %s", d.line, d.column, d.message);
    return st;
  }
  iso_sweep_run_options o = {1, 1, NULL, NULL, NULL, 0, 0};
  iso_sweep_run_stats rs;
  st = iso_sweep_run(s, c->dir, &o, &rs);
  if (st == ISO_OK)
    st = iso_sweep_report(s, c->dir, NULL, NULL, NULL, 0);
  iso_sweep_free(s);
  return st;
}

/* ---- cases --------------------------------------------------------------- */

static void load(void) { oom_loop("load", op_load, NULL, 0); }

/* A problem with a frames: section (named frames are copied at load). */
static iso_status op_load_frames(void *ctx)
{
  (void)ctx;
  iso_problem *p = NULL;
  iso_diag d;
  iso_status st = iso_problem_load(ISO_SOURCE_DIR "/tests/frames_named.yaml", &p, &d);
  if (st != ISO_OK)
    snprintf(oom_message, sizeof oom_message, "%d:%d: %s", d.line, d.column, d.message);
  if (st == ISO_OK && iso_problem_frame_count(p) != 2)
    st = ISO_EBUG;
  if (st != ISO_OK && p)
    st = ISO_EBUG; /* *out must stay NULL on failure */
  iso_problem_free(p);
  return st;
}

static void load_frames(void) { oom_loop("load_frames", op_load_frames, NULL, 0); }

static void modal(void)
{
  iso_problem *p = load_or_fail(BAND_PROBLEM);
  if (!p)
    return;
  oom_loop("modal", op_modal, (void *)iso_problem_model(p), 0);
  iso_problem_free(p);
}

/* A failed history allocation leaves the history short (optimize.h):
 * the search itself carries on. */
static void optimize(void)
{
  iso_problem *p = load_or_fail(BAND_PROBLEM);
  if (!p)
    return;
  oom_loop("optimize", op_optimize, p, 1);
  iso_problem_free(p);
}

static void response(void)
{
  iso_problem *p = load_or_fail(ENV_PROBLEM);
  if (!p)
    return;
  oom_loop("response", op_response, p, 0);
  iso_problem_free(p);
}

/* A case that fails for want of memory is a failed case, not a failed
 * run ("failed cases never stop a sweep"); a picture that cannot be drawn
 * is left out of the report: both absorb a failure. */
static void sweep(void)
{
  sweep_ctx c;
  char tmpl[] = "/tmp/isolayout-oom-XXXXXX";
  if (!mkdtemp(tmpl)) {
    FAILF("mkdtemp failed");
    return;
  }
  snprintf(c.file, sizeof c.file, "%s/s.yaml", tmpl);
  snprintf(c.dir, sizeof c.dir, "%s/out", tmpl);
  FILE *f = fopen(c.file, "w");
  if (!f) {
    FAILF("cannot write %s", c.file);
    return;
  }
  fprintf(f,
          "base: %s/problems/avionics_box_si.yaml\n"
          "action: modes\nplan: latin_hypercube\nsamples: 3\nseed: 5\n"
          "parameters:\n"
          "  - {field: body.mass, range: {from: 3.85, to: 5.35}}\n"
          "  - {field: \"*.kz\", range: {from: 61000, to: 195000, scale: log}}\n",
          ISO_SOURCE_DIR);
  fclose(f);
  oom_loop("sweep", op_sweep, &c, 1);
  char cmd[2200];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpl);
  if (system(cmd) != 0)
    FAILF("cannot remove %s", tmpl);
}

static const test_case cases[] = {
    {"load", load},
    {"load_frames", load_frames},
    {"modal", modal},
    {"optimize", optimize},
    {"response", response},
    {"sweep", sweep},
};

TEST_MAIN(cases)
