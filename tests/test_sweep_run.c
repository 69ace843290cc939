/*
 * test_sweep_run.c - the threaded sweep runner (src/sweep/sweep_run.c), its
 * journal and its report (src/report/sweep_report.c): rows identical whatever the
 * thread count, resuming after a stop or a torn journal line, refusing a
 * changed sweep, failed cases recorded without stopping the run, the
 * number format against printf, a yield with a known answer, the Wilson
 * interval, the tolerance corners, the baseline comparison and its check,
 * the estimate of what a run writes, and the journal read in chunks
 * (bounded memory, lines longer than the read buffer).
 *
 * Every sweep here runs in a fresh directory under $TMPDIR (or /tmp) that
 * the case removes at its end.
 */
#define _GNU_SOURCE
#include <ftw.h>
#include <signal.h>
#include <stdarg.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "isolayout.h"
#include "isolayout/sweep.h"
#include "isolayout/sweep_run.h"
#include "sweep_int.h"
#include "plot_int.h"
#include "text_int.h"
#include "test.h"

#define PI 3.14159265358979323846

/* ---- helpers ------------------------------------------------------------------ */

static char tmp_root[512];

static int rm_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
  (void)sb;
  (void)flag;
  (void)ftw;
  return remove(path);
}

static const char *tmp_dir(void)
{
  const char *base = getenv("TMPDIR");
  snprintf(tmp_root, sizeof tmp_root, "%s/isosweepXXXXXX", base && *base ? base : "/tmp");
  if (!mkdtemp(tmp_root))
    FAILF("cannot make a temporary directory");
  return tmp_root;
}

static void tmp_clean(void)
{
  if (tmp_root[0])
    nftw(tmp_root, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  tmp_root[0] = '\0';
}

static void path_of(char *out, size_t n, const char *a, const char *b)
{
  snprintf(out, n, "%s/%s", a, b);
}

static void write_text(const char *path, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void write_text(const char *path, const char *fmt, ...)
{
  FILE *f = fopen(path, "w");
  if (!f) {
    FAILF("cannot write %s", path);
    return;
  }
  va_list ap;
  va_start(ap, fmt);
  vfprintf(f, fmt, ap);
  va_end(ap);
  fclose(f);
}

static char *read_all(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)n + 1);
  if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
    free(buf);
    buf = NULL;
  }
  fclose(f);
  if (buf) {
    buf[n] = '\0';
    *len = (size_t)n;
  }
  return buf;
}

/* 1 when the two files have the same bytes (both must exist). */
static int same_file(const char *a, const char *b)
{
  size_t na = 0, nb = 0;
  char *x = read_all(a, &na), *y = read_all(b, &nb);
  int same = x && y && na == nb && memcmp(x, y, na) == 0;
  if (!x || !y)
    FAILF("missing %s", !x ? a : b);
  free(x);
  free(y);
  return same;
}

static int same_results(const char *d1, const char *d2)
{
  char a[1024], b[1024];
  int same = 1;
  const char *names[2] = {"results.csv", "results.jsonl"};
  for (int k = 0; k < 2; k++) {
    path_of(a, sizeof a, d1, names[k]);
    path_of(b, sizeof b, d2, names[k]);
    if (!same_file(a, b)) {
      FAILF("%s differs between %s and %s", names[k], d1, d2);
      same = 0;
    }
  }
  return same;
}

static iso_sweep *load_sweep(const char *path)
{
  iso_sweep *s = NULL;
  iso_diag d;
  if (iso_sweep_load(path, &s, &d) != ISO_OK)
    FAILF("the test sweep does not load: %s:%d:%d: %s", d.file, d.line, d.column, d.message);
  return s;
}

/* A modes sweep of the avionics box: mass, CG height and kz, latin
 * hypercube, n cases. */
static iso_sweep *avionics_sweep(const char *dir, const char *name, size_t n, unsigned seed)
{
  char path[1024];
  path_of(path, sizeof path, dir, name);
  write_text(path,
             "base: %s/problems/avionics_box_si.yaml\n"
             "action: modes\nplan: latin_hypercube\nsamples: %zu\nseed: %u\n"
             "parameters:\n"
             "  - {field: body.mass, range: {from: 3.85, to: 5.35}}\n"
             "  - {field: body.cg.z, range: {from: -0.012, to: 0.024}}\n"
             "  - {field: \"*.kz\", range: {from: 61000, to: 195000, scale: log}}\n",
             ISO_SOURCE_DIR, n, seed);
  return load_sweep(path);
}

static iso_status run_sweep(const iso_sweep *s, const char *dir, size_t jobs, int restart,
                            iso_sweep_run_stats *st)
{
  iso_sweep_run_options o = {jobs, restart, NULL, NULL, NULL, 0, 0};
  return iso_sweep_run(s, dir, &o, st);
}

/* The outcome column of dir/results.csv, [n]; NULL on failure. */
static int *outcomes(const char *dir, size_t n)
{
  char path[1024];
  path_of(path, sizeof path, dir, "results.csv");
  size_t len;
  char *text = read_all(path, &len);
  int *o = calloc(n ? n : 1, sizeof *o);
  if (!text || !o) {
    free(text);
    free(o);
    return NULL;
  }
  char *line = strchr(text, '\n');
  for (size_t i = 0; i < n && line; i++) {
    line++;
    char *comma = strchr(line, ',');
    if (!comma)
      break;
    o[i] = !strncmp(comma + 1, "ok,", 3) ? 0 : !strncmp(comma + 1, "unmet,", 6) ? 1 : 2;
    line = strchr(line, '\n');
  }
  free(text);
  return o;
}

/* Fields of one CSV row [p, end), quotes respected. */
static size_t csv_fields(const char *p, const char *end)
{
  size_t n = 1;
  int quoted = 0;
  for (; p < end; p++) {
    if (*p == '"')
      quoted = !quoted;
    else if (*p == ',' && !quoted)
      n++;
  }
  return n;
}

/* ---- number format ---------------------------------------------------------------- */

static void check_format(double v, int *bad)
{
  char want[64], got[40];
  snprintf(want, sizeof want, "%.17g", v);
  size_t n = iso__format_double(got, v);
  got[n] = '\0';
  if (strcmp(want, got) != 0 && (*bad)++ < 10)
    FAILF("%%.17g of %a: printf '%s', ours '%s'", v, want, got);
}

/* Byte for byte what printf writes, on values of every magnitude: random
 * bit patterns, decimal-looking numbers, integers, powers of two (whose
 * expansions end in ...5 and test the rounding ties), and neighbours of
 * the fast path's limits. */
static void number_format_matches_printf(void)
{
  uint64_t seed = 0x5eed2385ULL;
  int bad = 0;
  for (int i = 0; i < 400000; i++) {
    uint64_t bits = test_rng_next(&seed);
    double v;
    memcpy(&v, &bits, sizeof v);
    if (isfinite(v))
      check_format(v, &bad);
    double e = test_uniform(&seed, -12, 18);
    double m = test_uniform(&seed, 1, 10);
    check_format(m * pow(10, floor(e)), &bad);
    check_format(-m * pow(2, floor(e * 3)), &bad);
    check_format(floor(m * pow(10, floor(e))) / 1000, &bad);
  }
  for (int k = -80; k <= 60; k++) {
    check_format(ldexp(1.0, k), &bad);
    check_format(ldexp(3.0, k), &bad);
    check_format(nextafter(ldexp(1.0, k), 0), &bad);
    check_format(nextafter(ldexp(1.0, k), INFINITY), &bad);
  }
  for (int k = -8; k <= 17; k++) {
    double p = pow(10, k);
    check_format(p, &bad);
    check_format(nextafter(p, 0), &bad);
    check_format(nextafter(p, INFINITY), &bad);
    check_format(9.999999999999999e-1 * p, &bad);
  }
  const double special[] = {0.0, -0.0, 1e-6, 9.99999999999999e-7, 9007199254740992.0,
                            9007199254740991.0, 9007199254740993.0, 0.1, 0.2, 0.3, 1.0 / 3,
                            2.0 / 3, 1e-5, 1.5e-5, 123456.789, 5e-324, DBL_MAX, DBL_MIN,
                            4.35, 0.5, 2.5, 1e16, 1e17, 12345678901234567.0};
  for (size_t k = 0; k < sizeof special / sizeof special[0]; k++) {
    check_format(special[k], &bad);
    check_format(-special[k], &bad);
  }
  char t[40];
  ASSERT_EQ_INT(iso__format_double(t, NAN), 0);
  ASSERT_EQ_INT(iso__format_double(t, INFINITY), 0);
  ASSERT_EQ_INT(bad, 0);
}

/* ---- determinism ------------------------------------------------------------------- */

/* The same files for 1, 2 and 4 threads, and every row equal to the line a
 * lone worker gives for that case. */
static void rows_identical_for_any_thread_count(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s = avionics_sweep(dir, "s.yaml", 3000, 17);
  if (!s)
    goto done;
  char d[3][1024];
  size_t jobs[3] = {1, 2, 4};
  for (int k = 0; k < 3; k++) {
    char name[16];
    snprintf(name, sizeof name, "j%zu", jobs[k]);
    path_of(d[k], sizeof d[k], dir, name);
    iso_sweep_run_stats st;
    iso_status rc = run_sweep(s, d[k], jobs[k], 0, &st);
    ASSERT_EQ_INT(rc, ISO_OK);
    ASSERT_EQ_INT(st.done, 3000);
    ASSERT_EQ_INT(st.ran, 3000);
    ASSERT_EQ_INT(st.jobs, jobs[k]);
    ASSERT_EQ_INT(st.ok + st.unmet + st.failed, 3000);
  }
  same_results(d[0], d[1]);
  same_results(d[0], d[2]);
  /* the rows against a lone worker's lines */
  char path[1100];
  path_of(path, sizeof path, d[0], "results.csv");
  size_t len;
  char *csv = read_all(path, &len);
  iso_sweep_worker *w = iso__sweep_worker_new(s);
  ASSERT_TRUE(csv && w);
  if (csv && w) {
    char *head = iso__sweep_csv_header(s);
    ASSERT_TRUE(head && strncmp(csv, head, strlen(head)) == 0 && csv[strlen(head)] == '\n');
    const char *row = strchr(csv, '\n') + 1;
    size_t commas_head = csv_fields(head, head + strlen(head));
    for (size_t i = 0; i < 3000 && row; i++) {
      const char *line;
      size_t n;
      iso__sweep_run_case(w, i, &line, &n);
      const char *csv_part = strchr(strchr(line, '\t') + 1, '\t') + 1;
      const char *tab = strchr(csv_part, '\t');
      const char *eol = strchr(row, '\n');
      if (!eol || (size_t)(eol - row) != (size_t)(tab - csv_part) ||
          memcmp(row, csv_part, (size_t)(eol - row)) != 0) {
        FAILF("row %zu differs from the worker's line", i);
        break;
      }
      size_t fields = csv_fields(row, eol);
      if (fields != commas_head) {
        FAILF("row %zu has %zu fields, the header %zu", i, fields, commas_head);
        break;
      }
      row = eol + 1;
    }
    free(head);
  }
  free(csv);
  iso__sweep_worker_free(w);
done:
  iso_sweep_free(s);
  tmp_clean();
}

/* An optimize sweep gives the same rows on 1 and 2 threads (the
 * optimizer's seed is the design's, its budget evaluations only). */
static void optimize_rows_identical(void)
{
  const char *dir = tmp_dir();
  char path[1024], d1[1024], d2[1024];
  path_of(path, sizeof path, dir, "o.yaml");
  write_text(path,
             "base: %s/problems/avionics_box_si.yaml\naction: optimize\nplan: monte_carlo\n"
             "samples: 24\nseed: 5\nparameters:\n"
             "  - {field: body.mass, range: {from: 3.5, to: 6}}\n"
             "  - {field: design.kz.hi, range: {from: 90000, to: 400000}}\n",
             ISO_SOURCE_DIR);
  iso_sweep *s = load_sweep(path);
  if (s) {
    path_of(d1, sizeof d1, dir, "a");
    path_of(d2, sizeof d2, dir, "b");
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, d1, 1, 0, &st), ISO_OK);
    ASSERT_EQ_INT(run_sweep(s, d2, 2, 0, &st), ISO_OK);
    same_results(d1, d2);
    char *head = iso__sweep_csv_header(s);
    ASSERT_TRUE(head && strstr(head, ",evaluations,best.xa,best.yb,best.zp,best.kxy,best.kz"));
    free(head);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* ---- the journal --------------------------------------------------------------------- */

static volatile sig_atomic_t stop_now;
static size_t stop_after;

static void stop_when(const iso_sweep_progress *p, void *user)
{
  (void)user;
  if (p->done >= stop_after)
    stop_now = 1;
}

/* The stop flag ends a run early with its finished cases kept; the next run
 * does only the rest and the files equal an uninterrupted run's. */
static void stop_then_resume(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s = avionics_sweep(dir, "s.yaml", 40000, 3);
  char a[1024], b[1024];
  path_of(a, sizeof a, dir, "full");
  path_of(b, sizeof b, dir, "stopped");
  if (!s)
    goto done;
  iso_sweep_run_stats st;
  ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
  stop_now = 0;
  stop_after = 1;
  iso_sweep_run_options o = {2, 0, &stop_now, stop_when, NULL, 0.001, 0};
  iso_status rc = iso_sweep_run(s, b, &o, &st);
  ASSERT_EQ_INT(rc, ISO_EINTERRUPTED);
  ASSERT_TRUE(st.interrupted);
  ASSERT_TRUE(st.done > 0 && st.done < 40000);
  ASSERT_TRUE(strstr(st.message, "interrupted") != NULL);
  char res[1100];
  path_of(res, sizeof res, b, "results.csv");
  ASSERT_TRUE(access(res, F_OK) != 0); /* no results before the last case */
  size_t first = st.done;
  ASSERT_EQ_INT(run_sweep(s, b, 1, 0, &st), ISO_OK);
  ASSERT_EQ_INT(st.resumed, first);
  ASSERT_EQ_INT(st.ran, 40000 - first);
  same_results(a, b);
  /* a finished run run again only rewrites the same files */
  ASSERT_EQ_INT(run_sweep(s, b, 2, 0, &st), ISO_OK);
  ASSERT_EQ_INT(st.ran, 0);
  same_results(a, b);
done:
  iso_sweep_free(s);
  tmp_clean();
}

/* Ctrl-C during optimize cases that use their whole budget: the cases cut
 * short are not recorded, and the resumed run's files equal an
 * uninterrupted run's. */
static void optimize_stop_then_resume(void)
{
  const char *dir = tmp_dir();
  char path[1024], a[1024], b[1024];
  path_of(path, sizeof path, dir, "o.yaml");
  path_of(a, sizeof a, dir, "full");
  path_of(b, sizeof b, dir, "stopped");
  /* a grommet family too soft for the z band: every case spends its budget */
  write_text(path,
             "base: %s/problems/avionics_box_si.yaml\naction: optimize\nplan: monte_carlo\n"
             "samples: 6\nseed: 5\nparameters:\n"
             "  - {field: design.kz.hi, range: {from: 40000, to: 60000}}\n",
             ISO_SOURCE_DIR);
  iso_sweep *s = load_sweep(path);
  if (s) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.unmet, 6);
    stop_now = 0;
    stop_after = 1;
    iso_sweep_run_options o = {2, 0, &stop_now, stop_when, NULL, 0.001, 0};
    ASSERT_EQ_INT(iso_sweep_run(s, b, &o, &st), ISO_EINTERRUPTED);
    ASSERT_TRUE(st.done >= 1 && st.done < 6);
    char jp[1100];
    path_of(jp, sizeof jp, b, "journal");
    size_t len;
    char *j = read_all(jp, &len);
    ASSERT_TRUE(j && !strstr(j, "interrupted"));
    free(j);
    ASSERT_EQ_INT(run_sweep(s, b, 2, 0, &st), ISO_OK);
    same_results(a, b);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* A finished case reaches the journal file within a second or so even
 * when the next case takes long: a kill -9 then loses nothing finished.
 * A grid of 128 optimize cases on one thread (so cases are handed out two
 * at a time): case 0 a grommet family that meets the goals at once, case 1
 * one too soft for them with a budget of 10^9 evaluations, which runs
 * until the run is stopped.  The progress callback (on the runner's main
 * thread, every 50 ms) looks at the journal file 0.8 s after case 0 is
 * counted done (the tick writes a line within 0.5 s), then stops the run. */
static double first_done_at;
static size_t journal_lines_seen;
static char watched_journal[1100];

static double wall_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void watch_journal(const iso_sweep_progress *p, void *user)
{
  (void)user;
  if (p->done == 0 || stop_now)
    return;
  double now = wall_seconds();
  if (first_done_at == 0)
    first_done_at = now;
  if (now - first_done_at < 0.8) /* README: written within half a second */
    return;
  size_t len;
  char *j = read_all(watched_journal, &len);
  for (size_t k = 0; j && k < len; k++)
    journal_lines_seen += j[k] == '\n';
  free(j);
  ASSERT_EQ_INT(p->done, 1); /* case 1 cannot have finished */
  stop_now = 1;
}

static void finished_case_written_without_waiting(void)
{
  const char *dir = tmp_dir();
  char base[1024], path[1024], out[1024], src[1024];
  path_of(base, sizeof base, dir, "box.yaml");
  path_of(path, sizeof path, dir, "o.yaml");
  path_of(out, sizeof out, dir, "run");
  snprintf(src, sizeof src, "%s/problems/avionics_box_si.yaml", ISO_SOURCE_DIR);
  size_t len;
  char *text = read_all(src, &len);
  char *at = text ? strstr(text, "max_evaluations: 20000,") : NULL;
  ASSERT_TRUE(at != NULL);
  if (!at) {
    free(text);
    tmp_clean();
    return;
  }
  *at = '\0';
  write_text(base, "%smax_evaluations: 1000000000,%s", text,
             at + strlen("max_evaluations: 20000,"));
  free(text);
  write_text(path, "base: box.yaml\naction: optimize\nplan: grid\nparameters:\n"
                   "  - {field: body.mass, range: {from: 4.4, to: 4.6, count: 64}}\n"
                   "  - {field: design.kz.hi, values: [400000, 50000]}\n");
  iso_sweep *s = load_sweep(path);
  if (s) {
    path_of(watched_journal, sizeof watched_journal, out, "journal");
    stop_now = 0;
    first_done_at = 0;
    journal_lines_seen = 0;
    iso_sweep_run_options o = {1, 0, &stop_now, watch_journal, NULL, 0.05, 0};
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(iso_sweep_run(s, out, &o, &st), ISO_EINTERRUPTED);
    ASSERT_TRUE(first_done_at > 0);
    ASSERT_EQ_INT(journal_lines_seen, 1);
    ASSERT_EQ_INT(st.done, 1);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* A journal cut in the middle of its last line and with one flipped byte
 * in an earlier line (a power loss): both lines fail their check, the
 * journal is cut before the first of them, those cases run again, and the
 * results are the uninterrupted run's. */
static void torn_journal_lines_rerun(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s = avionics_sweep(dir, "s.yaml", 2000, 9);
  char a[1024], jpath[1100];
  path_of(a, sizeof a, dir, "run");
  path_of(jpath, sizeof jpath, a, "journal");
  if (!s)
    goto done;
  iso_sweep_run_stats st;
  ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
  char ref[1024];
  path_of(ref, sizeof ref, dir, "ref");
  ASSERT_EQ_INT(run_sweep(s, ref, 1, 0, &st), ISO_OK);
  size_t len;
  char *j = read_all(jpath, &len);
  ASSERT_TRUE(j != NULL && len > 100);
  if (!j)
    goto done;
  /* line 1500 gets one byte changed inside its row, the file loses its
   * last 7 bytes */
  size_t line = 0, at = 0;
  for (size_t k = 0; k < len && line < 1500; k++)
    if (j[k] == '\n') {
      line++;
      at = k + 1;
    }
  char *comma = memchr(j + at, ',', len - at);
  ASSERT_TRUE(comma != NULL);
  if (comma)
    comma[3] = comma[3] == '7' ? '8' : '7';
  FILE *f = fopen(jpath, "wb");
  ASSERT_TRUE(f && fwrite(j, 1, len - 7, f) == len - 7);
  if (f)
    fclose(f);
  free(j);
  iso_journal *jr = NULL;
  char msg[256];
  ASSERT_EQ_INT(iso__journal_open(a, s, 0, &jr, msg, sizeof msg), ISO_OK);
  if (jr) {
    ASSERT_EQ_INT(iso__journal_count(jr), 1500);
    iso__journal_close(jr);
  }
  ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
  ASSERT_EQ_INT(st.resumed, 1500);
  ASSERT_EQ_INT(st.ran, 500);
  same_results(a, ref);
done:
  iso_sweep_free(s);
  tmp_clean();
}

/* A directory holding another sweep's cases is refused with a message, and
 * cleared with restart. */
/* The directory lock: a run and a report are refused (ISO_EBUSY) while
 * another holder has DIR/.lock, and go once it is released; the lock is
 * not held after a run or a report returns. */
static void directory_lock_refuses_a_second_holder(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s = avionics_sweep(dir, "s.yaml", 200, 1);
  char a[1024];
  path_of(a, sizeof a, dir, "run");
  if (s) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
    iso_outdir *od = NULL;
    char msg[512];
    ASSERT_EQ_INT(iso_outdir_open(a, 0, &od, msg, sizeof msg), ISO_OK); /* free again */
    ASSERT_TRUE(od != NULL);
    ASSERT_EQ_INT(run_sweep(s, a, 1, 0, &st), ISO_EBUSY);
    ASSERT_TRUE(strstr(st.message, "in use by another isolayout run") != NULL);
    ASSERT_EQ_INT(run_sweep(s, a, 1, 1, &st), ISO_EBUSY); /* --restart too */
    iso_sweep_summary sum;
    ASSERT_EQ_INT(iso_sweep_report(s, a, NULL, &sum, msg, sizeof msg), ISO_EBUSY);
    ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
    ASSERT_TRUE(access(a, F_OK) == 0);
    ASSERT_EQ_INT(iso_sweep_report(s, a, NULL, &sum, msg, sizeof msg), ISO_OK);
    ASSERT_EQ_INT(sum.cases, 200);
    ASSERT_EQ_INT(run_sweep(s, a, 1, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.ran, 0);
    /* no directory to lock: the report's own error, not the lock's */
    char missing[1100];
    path_of(missing, sizeof missing, dir, "no-such-dir");
    ASSERT_EQ_INT(iso_sweep_report(s, missing, NULL, &sum, msg, sizeof msg), ISO_EIO);
    ASSERT_TRUE(strstr(msg, "results.csv") != NULL);
    ASSERT_TRUE(access(missing, F_OK) != 0);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* A directory holding a file isolayout did not write is refused (and
 * left as it was); --force writes there and keeps the file; --restart
 * removes what the last run wrote, and only that. */
static void foreign_directory_refused_user_files_kept(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s = avionics_sweep(dir, "s.yaml", 50, 1);
  char a[1024], pic[1100], lock[1100];
  path_of(a, sizeof a, dir, "mine");
  ASSERT_TRUE(mkdir(a, 0777) == 0);
  path_of(pic, sizeof pic, a, "scatter_mine.svg");
  path_of(lock, sizeof lock, a, ".lock");
  write_text(pic, "<svg/>\n");
  if (s) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, a, 1, 0, &st), ISO_EEXIST);
    ASSERT_TRUE(strstr(st.message, "scatter_mine.svg") != NULL);
    ASSERT_TRUE(access(lock, F_OK) != 0); /* a refused run leaves no lock */
    iso_sweep_run_options o = {1, 0, NULL, NULL, NULL, 0, 1};
    ASSERT_EQ_INT(iso_sweep_run(s, a, &o, &st), ISO_OK); /* --force */
    ASSERT_TRUE(access(pic, F_OK) == 0);
    ASSERT_EQ_INT(run_sweep(s, a, 1, 1, &st), ISO_OK); /* --restart */
    ASSERT_TRUE(access(pic, F_OK) == 0);
    ASSERT_TRUE(access(lock, F_OK) != 0);
  }
  iso_sweep_free(s);
  tmp_clean();
}

static void changed_sweep_refused_unless_restart(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s1 = avionics_sweep(dir, "s1.yaml", 500, 1);
  iso_sweep *s2 = avionics_sweep(dir, "s2.yaml", 500, 2);
  char a[1024], b[1024];
  path_of(a, sizeof a, dir, "run");
  path_of(b, sizeof b, dir, "fresh");
  if (s1 && s2) {
    ASSERT_TRUE(iso_sweep_fingerprint(s1) != iso_sweep_fingerprint(s2));
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s1, a, 2, 0, &st), ISO_OK);
    iso_status rc = run_sweep(s2, a, 2, 0, &st);
    ASSERT_EQ_INT(rc, ISO_EINVAL);
    ASSERT_TRUE(strstr(st.message, "different sweep") != NULL);
    ASSERT_EQ_INT(st.ran, 0);
    ASSERT_EQ_INT(run_sweep(s2, a, 2, 1, &st), ISO_OK);
    ASSERT_EQ_INT(st.resumed, 0);
    ASSERT_EQ_INT(st.ran, 500);
    ASSERT_EQ_INT(run_sweep(s2, b, 1, 0, &st), ISO_OK);
    same_results(a, b);
  }
  iso_sweep_free(s1);
  iso_sweep_free(s2);
  tmp_clean();
}

/* A case the sweep rejects (negative mass) is recorded as failed with its
 * reason; the others run. */
static void failed_cases_recorded(void)
{
  const char *dir = tmp_dir();
  char path[1024], out[1024];
  path_of(path, sizeof path, dir, "f.yaml");
  path_of(out, sizeof out, dir, "run");
  write_text(path,
             "base: %s/problems/avionics_box_si.yaml\naction: modes\nplan: grid\n"
             "parameters:\n  - {field: body.mass, values: [4.5, -1, 5, 0, 6]}\n",
             ISO_SOURCE_DIR);
  iso_sweep *s = load_sweep(path);
  if (s) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, out, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.failed, 2);
    ASSERT_EQ_INT(st.done, 5);
    int *o = outcomes(out, 5);
    ASSERT_TRUE(o != NULL);
    if (o) {
      ASSERT_EQ_INT(o[1], 2);
      ASSERT_EQ_INT(o[3], 2);
      ASSERT_TRUE(o[0] != 2 && o[2] != 2 && o[4] != 2);
    }
    free(o);
    char p[1100];
    path_of(p, sizeof p, out, "results.jsonl");
    size_t len;
    char *j = read_all(p, &len);
    ASSERT_TRUE(j && strstr(j, "{\"case\": 1, \"outcome\": \"failed\", \"reason\": \"body.mass"));
    ASSERT_TRUE(j && strstr(j, "\"frequencies_hz\": [null, null, null, null, null, null]"));
    free(j);
    iso_sweep_summary sum;
    char msg[256];
    ASSERT_EQ_INT(iso_sweep_report(s, out, NULL, &sum, msg, sizeof msg), ISO_OK);
    ASSERT_EQ_INT(sum.failed, 2);
    ASSERT_EQ_INT(sum.cases, 5);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* A response sweep writes each environment's sway, load and CG columns. */
static void response_columns(void)
{
  const char *dir = tmp_dir();
  char path[1024], out[1024];
  path_of(path, sizeof path, dir, "r.yaml");
  path_of(out, sizeof out, dir, "run");
  write_text(path,
             "base: %s/problems/avionics_environments.yaml\naction: response\n"
             "plan: monte_carlo\nsamples: 6\nseed: 4\nparameters:\n"
             "  - {field: body.mass, tolerance: {relative: 0.1}}\n",
             ISO_SOURCE_DIR);
  iso_sweep *s = load_sweep(path);
  if (s) {
    const iso_problem *p = iso_sweep_base(s);
    char *head = iso__sweep_csv_header(s);
    ASSERT_TRUE(head != NULL);
    for (size_t e = 0; head && e < iso_problem_environment_count(p); e++) {
      char col[200];
      snprintf(col, sizeof col, ",%s.max_sway,%s.max_load,%s.cg_x,",
               iso_problem_environment(p, e)->name, iso_problem_environment(p, e)->name,
               iso_problem_environment(p, e)->name);
      if (!strstr(head, col))
        FAILF("the header has no %s: %s", col, head);
      const char *en = iso_problem_environment(p, e)->name;
      snprintf(col, sizeof col, ",%s.cg_rz,%s.mount_force,%s.transmitted_force", en, en, en);
      if (!strstr(head, col))
        FAILF("the header has no %s: %s", col, head);
    }
    size_t head_fields = 1;
    for (const char *q = head; q && *q; q++)
      head_fields += *q == ',';
    free(head);
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, out, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.failed, 0);
    char jp[1100];
    path_of(jp, sizeof jp, out, "results.jsonl");
    size_t len;
    char *j = read_all(jp, &len);
    ASSERT_TRUE(j && strstr(j, "\"environments\": {\"") && !strstr(j, "\"cg\": [null"));
    ASSERT_TRUE(j && strstr(j, "], \"mount_force\": ") && strstr(j, ", \"transmitted_force\": ") &&
                !strstr(j, "\"transmitted_force\": null"));
    free(j);
    /* every CSV row has the header's fields */
    path_of(jp, sizeof jp, out, "results.csv");
    char *csv = read_all(jp, &len);
    ASSERT_TRUE(csv != NULL);
    for (char *line = csv; csv && *line;) {
      char *end = strchr(line, '\n');
      size_t fields = 1;
      int quoted = 0; /* the reason may hold commas inside its quotes */
      for (char *q = line; q < (end ? end : line + strlen(line)); q++) {
        quoted ^= *q == '"';
        fields += *q == ',' && !quoted;
      }
      ASSERT_EQ_INT(fields, head_fields);
      line = end ? end + 1 : line + strlen(line);
    }
    free(csv);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* ---- yield ------------------------------------------------------------------------------- */

static double phi(double z) { return 0.5 * erfc(-z / sqrt(2.0)); }

/* A layout whose y mode is a lone spring: four corner mounts in the CG's
 * plane carry x, z and the rotations with ky = 0, a centre mount C at the
 * CG carries y alone, so f_y = sqrt(k_C / m) / (2 pi) exactly.  A band goal
 * on that mode and a normal tolerance on "*.ky" (only C's is not 0): the
 * yield must be P(k_lo <= k <= k_hi) for k ~ N(k0, (r k0 / 3)^2), with
 * k_lo,hi = k0 (f_lo,hi / f0)^2, within three binomial standard errors. */
static void yield_of_one_spring(void)
{
  const char *dir = tmp_dir();
  const double mass = 10, k0 = 25266.0, rel = 0.1, flo = 7.9, fhi = 8.15;
  const size_t n = 20000;
  char prob[1024], sw[1024], out[1024];
  path_of(prob, sizeof prob, dir, "spring.yaml");
  path_of(sw, sizeof sw, dir, "tol.yaml");
  path_of(out, sizeof out, dir, "run");
  write_text(prob,
             "units: SI\nbody: {mass: %g, inertia: {Jx: 0.5, Jy: 0.6, Jz: 0.7}, cg: [0, 0, 0]}\n"
             "isolators:\n"
             "  - {name: A, position: [0.2, 0.15, 0], stiffness: [40000, 0, 40000]}\n"
             "  - {name: B, position: [0.2, -0.15, 0], stiffness: [40000, 0, 40000]}\n"
             "  - {name: D, position: [-0.2, 0.15, 0], stiffness: [40000, 0, 40000]}\n"
             "  - {name: E, position: [-0.2, -0.15, 0], stiffness: [40000, 0, 40000]}\n"
             "  - {name: C, position: [0, 0, 0], stiffness: [0, %.17g, 0]}\n"
             "design:\n"
             "  variables: [{name: cx, set: [C.x], bounds: [-0.01, 0.01], start: 0}]\n"
             "  goals: [{band: {dof: y, min_hz: %g, max_hz: %g}}]\n",
             mass, k0, flo, fhi);
  write_text(sw,
             "base: spring.yaml\naction: modes\nplan: monte_carlo\nsamples: %zu\nseed: 77\n"
             "parameters:\n  - {field: \"*.ky\", tolerance: {relative: %g, distribution: normal}}\n",
             n, rel);
  iso_sweep *s = load_sweep(sw);
  if (!s)
    goto done;
  ASSERT_TRUE(iso_sweep_is_tolerance(s));
  /* the nominal y frequency, from the solver */
  iso_modal_work *mw = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(mw, iso_problem_model(iso_sweep_base(s)), &md), ISO_OK);
  iso_modal_work_free(mw);
  double f0 = 0;
  for (int j = 0; j < 6; j++)
    if (md.dominant_dof[j] == ISO_DOF_Y)
      f0 = md.freq_hz[j];
  ASSERT_REL(f0, sqrt(k0 / mass) / (2 * PI), 1e-12);
  iso_sweep_run_stats st;
  ASSERT_EQ_INT(run_sweep(s, out, 0, 0, &st), ISO_OK);
  iso_sweep_summary sum;
  char msg[256];
  ASSERT_EQ_INT(iso_sweep_report(s, out, NULL, &sum, msg, sizeof msg), ISO_OK);
  ASSERT_TRUE(sum.tolerance);
  ASSERT_EQ_INT(sum.cases, n);
  ASSERT_EQ_INT(sum.failed, 0);
  double sigma = rel / 3, a = (flo / f0) * (flo / f0), b = (fhi / f0) * (fhi / f0);
  double p = phi((b - 1) / sigma) - phi((a - 1) / sigma);
  double se = sqrt(p * (1 - p) / (double)n);
  ASSERT_NEAR(sum.yield, p, 3 * se);
  ASSERT_TRUE(sum.yield_lo <= sum.yield && sum.yield <= sum.yield_hi);
  ASSERT_TRUE(sum.yield_lo <= p && p <= sum.yield_hi);
  ASSERT_TRUE(p > 0.2 && p < 0.8); /* the test means something */
done:
  iso_sweep_free(s);
  tmp_clean();
}

/* Wilson score intervals against published values (Newcombe, Stat. Med.
 * 17 (1998) 857, table I: 81/263 -> 0.2553-0.3662; 15/148 ->
 * 0.0624-0.1605; 0/10 -> 0-0.2775; 1/29 -> 0.0061-0.1718). */
static void wilson_interval_known_values(void)
{
  const double z = 1.959963984540054;
  struct {
    size_t k, n;
    double lo, hi;
  } t[] = {{81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 10, 0.0, 0.2775},
           {1, 29, 0.0061, 0.1718}, {10, 10, 0.7225, 1.0}};
  for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
    double lo, hi;
    iso_wilson_interval(t[i].k, t[i].n, z, &lo, &hi);
    ASSERT_NEAR(lo, t[i].lo, 5e-5);
    ASSERT_NEAR(hi, t[i].hi, 5e-5);
  }
}

/* Every stiffness scaled by s scales every frequency by sqrt(s); a corner's
 * outcome is the scoring of that layout. */
static void corners_scale_frequencies(void)
{
  iso_sweep *s = NULL;
  iso_diag d;
  char path[1024];
  snprintf(path, sizeof path, "%s/problems/avionics_box_si.yaml", ISO_SOURCE_DIR);
  ASSERT_EQ_INT(iso_sweep_tolerance(path, 0.1, 0, 10, 1, &s, &d), ISO_OK);
  if (!s)
    return;
  iso_sweep_corner c[ISO_SWEEP_CORNERS];
  ASSERT_EQ_INT(iso_sweep_corners(s, 0.1, c), ISO_OK);
  iso_modal_work *mw = iso_modal_work_new();
  iso_modes md;
  ASSERT_EQ_INT(iso_modal_solve(mw, iso_problem_model(iso_sweep_base(s)), &md), ISO_OK);
  iso_modal_work_free(mw);
  ASSERT_TRUE(strcmp(c[0].name, "all -r") == 0 && strcmp(c[1].name, "all +r") == 0);
  ASSERT_TRUE(strcmp(c[4].name, "ky -r") == 0 && c[4].scale[1] == 0.9 && c[4].scale[0] == 1);
  for (int j = 0; j < 6; j++) {
    ASSERT_REL(c[0].freq_hz[j], md.freq_hz[j] * sqrt(0.9), 1e-12);
    ASSERT_REL(c[1].freq_hz[j], md.freq_hz[j] * sqrt(1.1), 1e-12);
  }
  for (int k = 0; k < ISO_SWEEP_CORNERS; k++) {
    ASSERT_EQ_INT(c[k].goals, 4);
    ASSERT_EQ_INT(c[k].outcome, c[k].goals_met == c[k].goals ? 0 : 1);
  }
  ASSERT_EQ_INT(iso_sweep_corners(s, 1.0, c), ISO_EINVAL);
  iso_sweep_free(s);
}

/* ---- baseline ------------------------------------------------------------------------------ */

/* The same sweep over a base whose band goal was widened: the report lists
 * exactly the cases whose outcome differs. */
static void baseline_lists_changed_cases(void)
{
  const char *dir = tmp_dir();
  char base2[1024], sw1[1024], sw2[1024], o1[1024], o2[1024], orig[1024];
  snprintf(orig, sizeof orig, "%s/problems/avionics_box_si.yaml", ISO_SOURCE_DIR);
  path_of(base2, sizeof base2, dir, "wide.yaml");
  size_t len;
  char *text = read_all(orig, &len);
  char *band = text ? strstr(text, "min_hz: 30, max_hz: 75") : NULL;
  ASSERT_TRUE(band != NULL);
  if (!band) {
    free(text);
    tmp_clean();
    return;
  }
  memcpy(band, "min_hz: 30, max_hz: 82", 22);
  write_text(base2, "%s", text);
  free(text);
  const char *params = "action: modes\nplan: monte_carlo\nsamples: 800\nseed: 8\n"
                       "parameters:\n  - {field: \"*.kz\", range: {from: 70000, to: 190000}}\n";
  path_of(sw1, sizeof sw1, dir, "a.yaml");
  path_of(sw2, sizeof sw2, dir, "b.yaml");
  write_text(sw1, "base: %s\n%s", orig, params);
  write_text(sw2, "base: wide.yaml\n%s", params);
  path_of(o1, sizeof o1, dir, "base_run");
  path_of(o2, sizeof o2, dir, "new_run");
  iso_sweep *s1 = load_sweep(sw1), *s2 = load_sweep(sw2);
  if (s1 && s2) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s1, o1, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(run_sweep(s2, o2, 2, 0, &st), ISO_OK);
    int *a = outcomes(o1, 800), *b = outcomes(o2, 800);
    size_t changed = 0;
    for (size_t i = 0; a && b && i < 800; i++)
      changed += a[i] != b[i];
    ASSERT_TRUE(changed > 0);
    iso_sweep_summary sum;
    char msg[256];
    ASSERT_EQ_INT(iso_sweep_report(s2, o2, o1, &sum, msg, sizeof msg), ISO_OK);
    ASSERT_TRUE(sum.have_baseline);
    ASSERT_EQ_INT(sum.baseline_changed, changed);
    ASSERT_EQ_INT(sum.baseline_missing, 0);
    char p[1100];
    path_of(p, sizeof p, o2, "baseline_changes.csv");
    char *list = read_all(p, &len);
    size_t lines = 0;
    for (size_t k = 0; list && k < len; k++)
      lines += list[k] == '\n';
    ASSERT_EQ_INT(lines, changed + 1);
    /* the first changed case is listed with both outcomes */
    for (size_t i = 0; a && b && list && i < 800; i++)
      if (a[i] != b[i]) {
        static const char *const nm[3] = {"ok", "unmet", "failed"};
        char want[64];
        snprintf(want, sizeof want, "\n%zu,%s,%s,", i, nm[a[i]], nm[b[i]]);
        ASSERT_TRUE(strstr(list, want) != NULL);
        break;
      }
    free(list);
    path_of(p, sizeof p, o2, "summary.md");
    char *md = read_all(p, &len);
    ASSERT_TRUE(md && strstr(md, "## Against the baseline"));
    free(md);
    free(a);
    free(b);
    ASSERT_EQ_INT(iso_sweep_report(s2, o2, dir, &sum, msg, sizeof msg), ISO_EIO);
  }
  iso_sweep_free(s1);
  iso_sweep_free(s2);
  tmp_clean();
}

/* A baseline that is not a sweep's results is refused before a run (so the
 * CLI exits 2 without running), one of another sweep is compared with a
 * warning in the check and in summary.md. */
static void baseline_check_refuses_and_warns(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s1 = avionics_sweep(dir, "s1.yaml", 120, 1);
  iso_sweep *s2 = avionics_sweep(dir, "s2.yaml", 120, 2);
  iso_sweep *s3 = avionics_sweep(dir, "s3.yaml", 90, 1);
  char a[1024], b[1024], p[1100], bad[1024];
  path_of(a, sizeof a, dir, "a");
  path_of(b, sizeof b, dir, "b");
  if (s1 && s2 && s3) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s1, a, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(run_sweep(s2, b, 2, 0, &st), ISO_OK);
    iso_sweep_baseline info;
    char msg[1200];
    /* missing */
    path_of(bad, sizeof bad, dir, "nowhere");
    ASSERT_EQ_INT(iso_sweep_baseline_check(s1, bad, &info, msg, sizeof msg), ISO_ENOTFOUND);
    ASSERT_TRUE(strstr(msg, "no results.csv") != NULL);
    /* not a sweep's results: its header, then a row cut short */
    path_of(bad, sizeof bad, dir, "bad");
    ASSERT_TRUE(mkdir(bad, 0777) == 0);
    path_of(p, sizeof p, bad, "results.csv");
    write_text(p, "name,value\nx,1\n");
    ASSERT_EQ_INT(iso_sweep_baseline_check(s1, bad, &info, msg, sizeof msg), ISO_EPARSE);
    ASSERT_TRUE(strstr(msg, "not a sweep's results") != NULL);
    char ra[1100];
    path_of(ra, sizeof ra, a, "results.csv");
    size_t len;
    char *text = read_all(ra, &len);
    ASSERT_TRUE(text != NULL && len > 3000);
    if (text)
      write_text(p, "%.3000s", text);
    free(text);
    ASSERT_EQ_INT(iso_sweep_baseline_check(s1, bad, &info, msg, sizeof msg), ISO_EPARSE);
    ASSERT_TRUE(strstr(msg, "does not match the header") != NULL);
    /* unreadable: results.csv is a directory */
    ASSERT_TRUE(remove(p) == 0 && mkdir(p, 0777) == 0);
    ASSERT_EQ_INT(iso_sweep_baseline_check(s1, bad, &info, msg, sizeof msg), ISO_EIO);
    ASSERT_TRUE(strstr(msg, "Is a directory") != NULL);
    /* this sweep's own, another sweep's, another case count */
    ASSERT_EQ_INT(iso_sweep_baseline_check(s1, a, &info, msg, sizeof msg), ISO_OK);
    ASSERT_TRUE(info.same && info.has_id && info.cases == 120 && !info.warning[0]);
    ASSERT_EQ_INT(iso_sweep_baseline_check(s2, a, &info, msg, sizeof msg), ISO_OK);
    ASSERT_TRUE(!info.same && info.has_id);
    ASSERT_TRUE(info.fingerprint == (unsigned long long)iso_sweep_fingerprint(s1));
    ASSERT_TRUE(strstr(info.warning, "different sweep") != NULL);
    ASSERT_EQ_INT(iso_sweep_baseline_check(s3, a, &info, msg, sizeof msg), ISO_OK);
    ASSERT_TRUE(!info.same && strstr(info.warning, "it holds 120 cases, this sweep 90"));
    /* the report says so in summary.md, and not for its own sweep */
    iso_sweep_summary sum;
    ASSERT_EQ_INT(iso_sweep_report(s2, b, a, &sum, msg, sizeof msg), ISO_OK);
    path_of(p, sizeof p, b, "summary.md");
    char *md = read_all(p, &len);
    ASSERT_TRUE(md && strstr(md, "**Warning:**") && strstr(md, "different sweep"));
    free(md);
    ASSERT_EQ_INT(iso_sweep_report(s1, a, a, &sum, msg, sizeof msg), ISO_OK);
    path_of(p, sizeof p, a, "summary.md");
    md = read_all(p, &len);
    ASSERT_TRUE(md && strstr(md, "## Against the baseline") && !strstr(md, "**Warning:**"));
    free(md);
  }
  iso_sweep_free(s1);
  iso_sweep_free(s2);
  iso_sweep_free(s3);
  tmp_clean();
}

/* ---- the size of a run ------------------------------------------------------------------- */

static double file_bytes(const char *dir, const char *name)
{
  char p[1100];
  path_of(p, sizeof p, dir, name);
  struct stat sb;
  if (stat(p, &sb) != 0) {
    FAILF("no %s", p);
    return 0;
  }
  return (double)sb.st_size;
}

/* Runs s into dir and compares what it wrote with iso_sweep_estimate():
 * each file within tol, the three together within all. */
static void estimate_against_run(const iso_sweep *s, const char *dir, double tol, double all)
{
  iso_sweep_size z;
  ASSERT_EQ_INT(iso_sweep_estimate(s, &z), ISO_OK);
  ASSERT_EQ_INT(z.cases, iso_sweep_case_count(s));
  ASSERT_TRUE(z.total == z.journal + z.csv + z.jsonl);
  iso_sweep_run_stats st;
  ASSERT_EQ_INT(run_sweep(s, dir, 2, 0, &st), ISO_OK);
  double j = file_bytes(dir, "journal"), c = file_bytes(dir, "results.csv"),
         l = file_bytes(dir, "results.jsonl");
  fprintf(stderr, "%s: journal %.0f bytes (estimate / written %.3f), results.csv %.0f (%.3f), "
                  "results.jsonl %.0f (%.3f), all %.3f\n",
          dir, j, (double)z.journal / j, c, (double)z.csv / c, l, (double)z.jsonl / l,
          (double)z.total / (j + c + l));
  ASSERT_REL((double)z.journal, j, tol);
  ASSERT_REL((double)z.csv, c, tol);
  ASSERT_REL((double)z.jsonl, l, tol);
  ASSERT_REL((double)z.total, j + c + l, all);
}

/* The estimate of what a run writes, against what runs of every action
 * write: within 10 % in all and 15 % for each file (the estimate's case
 * misses its first goal: a sweep whose cases all meet their goals has no
 * reason and an objective of 0 in its rows, one whose cases miss several
 * has longer reasons; the CSV rows, the shortest, show it most).  The
 * optimize sweep: 15 % and 25 %, its every case is ok and its best
 * stiffnesses sit on their bounds (short integers): a short row. */
static void estimate_matches_written_bytes(void)
{
  const char *dir = tmp_dir();
  char path[1024], out[1024];
  /* modes, goals scored */
  iso_sweep *s = avionics_sweep(dir, "m.yaml", 400, 3);
  path_of(out, sizeof out, dir, "m");
  if (s)
    estimate_against_run(s, out, 0.15, 0.10);
  iso_sweep_free(s);
  /* modes, the frequencies only */
  path_of(path, sizeof path, dir, "f.yaml");
  write_text(path,
             "base: %s/problems/avionics_box_si.yaml\naction: modes\nplan: monte_carlo\n"
             "samples: 300\nseed: 2\noutputs: [frequencies_hz]\nparameters:\n"
             "  - {field: body.mass, range: {from: 3.85, to: 5.35}}\n",
             ISO_SOURCE_DIR);
  path_of(out, sizeof out, dir, "f");
  if ((s = load_sweep(path)))
    estimate_against_run(s, out, 0.15, 0.10);
  iso_sweep_free(s);
  /* a tolerance study (a column per stiffness) */
  char best[1024];
  snprintf(best, sizeof best, "%s/results/avionics_box_si/best.yaml", ISO_SOURCE_DIR);
  iso_diag d;
  path_of(out, sizeof out, dir, "t");
  if (iso_sweep_tolerance(best, 0.1, 0, 500, 1, &s, &d) == ISO_OK)
    estimate_against_run(s, out, 0.15, 0.10);
  else
    FAILF("%s:%d:%d: %s", d.file, d.line, d.column, d.message);
  iso_sweep_free(s);
  /* response: each environment's columns */
  path_of(path, sizeof path, dir, "r.yaml");
  write_text(path,
             "base: %s/problems/avionics_environments.yaml\naction: response\n"
             "plan: monte_carlo\nsamples: 8\nseed: 4\nparameters:\n"
             "  - {field: body.mass, tolerance: {relative: 0.1}}\n",
             ISO_SOURCE_DIR);
  path_of(out, sizeof out, dir, "r");
  if ((s = load_sweep(path)))
    estimate_against_run(s, out, 0.15, 0.10);
  iso_sweep_free(s);
  /* optimize: evaluations and the best point */
  path_of(path, sizeof path, dir, "o.yaml");
  write_text(path,
             "base: %s/problems/avionics_box_si.yaml\naction: optimize\nplan: monte_carlo\n"
             "samples: 6\nseed: 5\nparameters:\n"
             "  - {field: body.mass, range: {from: 3.5, to: 6}}\n",
             ISO_SOURCE_DIR);
  path_of(out, sizeof out, dir, "o");
  if ((s = load_sweep(path)))
    estimate_against_run(s, out, 0.25, 0.15);
  iso_sweep_free(s);
  tmp_clean();
}

/* What a sweep of 10^8 cases would write, without running it: far over
 * ISO_SWEEP_MAX_BYTES, and the outputs: key shrinks it. */
static void estimate_of_a_huge_sweep(void)
{
  const char *dir = tmp_dir();
  char path[1024];
#define HUGE_SWEEP(outputs)                                                              \
  "base: %s/problems/avionics_box_si.yaml\naction: modes\nplan: monte_carlo\n"              \
  "samples: 100000000\n" outputs "parameters:\n"                                          \
  "  - {field: body.mass, range: {from: 3.85, to: 5.35}}\n"                                \
  "  - {field: \"*.kz\", range: {from: 61000, to: 195000}}\n"
  path_of(path, sizeof path, dir, "all.yaml");
  write_text(path, HUGE_SWEEP(""), ISO_SOURCE_DIR);
  iso_sweep *all = load_sweep(path);
  path_of(path, sizeof path, dir, "few.yaml");
  write_text(path, HUGE_SWEEP("outputs: [frequencies_hz]\n"), ISO_SOURCE_DIR);
  iso_sweep *few = load_sweep(path);
#undef HUGE_SWEEP
  iso_sweep_size za, zf;
  if (all && few) {
    ASSERT_EQ_INT(iso_sweep_estimate(all, &za), ISO_OK);
    ASSERT_EQ_INT(iso_sweep_estimate(few, &zf), ISO_OK);
    ASSERT_EQ_INT(za.cases, 100000000);
    ASSERT_TRUE(za.total > 10 * (uint64_t)ISO_SWEEP_MAX_BYTES);
    ASSERT_TRUE(zf.total < za.total && zf.row_bytes < za.row_bytes);
    /* a row of this sweep is some 600-800 bytes of CSV and JSON */
    ASSERT_TRUE(za.row_bytes > 500 && za.row_bytes < 1000);
  }
  ASSERT_EQ_INT(iso_sweep_estimate(NULL, &za), ISO_EINVAL);
  iso_sweep_free(all);
  iso_sweep_free(few);
  tmp_clean();
}

/* ---- the journal, streamed ------------------------------------------------------------------ */

/* kB of a field of /proc/self/status ("VmHWM", "VmRSS"), -1 if none. */
static long status_kb(const char *name)
{
  FILE *f = fopen("/proc/self/status", "r");
  char line[256];
  long v = -1;
  size_t n = strlen(name);
  while (f && fgets(line, sizeof line, f))
    if (!strncmp(line, name, n) && line[n] == ':')
      v = atol(line + n + 1);
  if (f)
    fclose(f);
  return v;
}

/* Resuming a finished sweep of 60,000 cases (a journal of some 60 MB)
 * reads the journal in chunks: opening it and writing the results from it
 * raise the peak memory by a few MB, not by the journal's size. */
static void journal_resume_memory_bounded(void)
{
  const char *dir = tmp_dir();
  iso_sweep *s = avionics_sweep(dir, "s.yaml", 60000, 4);
  char a[1024], ref[1024], p[1100], q[1100];
  path_of(a, sizeof a, dir, "run");
  path_of(ref, sizeof ref, dir, "ref");
  if (s) {
    iso_sweep_run_stats st;
    ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
    ASSERT_TRUE(mkdir(ref, 0777) == 0);
    const char *names[2] = {"results.csv", "results.jsonl"};
    for (int k = 0; k < 2; k++) { /* the streamed results, to compare with */
      path_of(p, sizeof p, a, names[k]);
      path_of(q, sizeof q, ref, names[k]);
      ASSERT_TRUE(rename(p, q) == 0);
    }
    double journal = file_bytes(a, "journal");
    ASSERT_TRUE(journal > 40e6);
    /* The peak from here on (Linux: writing 5 to clear_refs resets it). */
    FILE *f = fopen("/proc/self/clear_refs", "w");
    int reset = f && fputs("5", f) >= 0;
    if (f)
      reset = fclose(f) == 0 && reset;
    long before = status_kb("VmRSS");
    iso_journal *j = NULL;
    char msg[512];
    ASSERT_EQ_INT(iso__journal_open(a, s, 0, &j, msg, sizeof msg), ISO_OK);
    if (j) {
      ASSERT_EQ_INT(iso__journal_count(j), 60000);
      ASSERT_EQ_INT(iso__journal_finish(j, s), ISO_OK);
      iso__journal_close(j);
    }
    long peak = status_kb("VmHWM");
    if (reset && before > 0 && peak > 0) {
      double grew = 1024.0 * (double)(peak - before);
      if (!(grew < 16e6))
        FAILF("resuming a %.0f MB journal raised the peak memory by %.1f MB (want < 16)",
              journal / 1e6, grew / 1e6);
    } else
      fprintf(stderr, "note: /proc/self/clear_refs not available: peak memory unchecked\n");
    same_results(a, ref);
  }
  iso_sweep_free(s);
  tmp_clean();
}

/* Lines longer than the journal's read buffer (1 MiB: a tolerance study of
 * 8,000 isolators has 24,000 columns): whole ones are found, one cut short
 * or changed far from its start ends the journal there, a duplicate counts
 * once, and the results written from the journal are the streamed ones. */
static void journal_long_lines(void)
{
  const char *dir = tmp_dir();
  char prob[1024], a[1024], ref[1024], jp[1100];
  path_of(prob, sizeof prob, dir, "ring.yaml");
  FILE *f = fopen(prob, "w");
  ASSERT_TRUE(f != NULL);
  if (!f) {
    tmp_clean();
    return;
  }
  fprintf(f, "units: SI\nbody: {mass: 400, inertia: {Jx: 21, Jy: 25, Jz: 32}, "
             "cg: [0.01, -0.02, 0.05]}\nisolators:\n");
  for (int i = 0; i < 8000; i++) {
    double t = 2 * PI * i / 8000;
    fprintf(f, "  - {name: M%d, position: [%.6f, %.6f, -0.05], stiffness: [%d, %d, %d]}\n", i,
            0.5 * cos(t), 0.35 * sin(t), 800 + i % 7, 900 + i % 5, 1500 + i % 11);
  }
  fclose(f);
  iso_sweep *s = NULL;
  iso_diag d;
  if (iso_sweep_tolerance(prob, 0.1, 0, 6, 3, &s, &d) != ISO_OK) {
    FAILF("%s:%d:%d: %s", d.file, d.line, d.column, d.message);
    tmp_clean();
    return;
  }
  path_of(a, sizeof a, dir, "run");
  path_of(ref, sizeof ref, dir, "ref");
  path_of(jp, sizeof jp, a, "journal");
  iso_sweep_run_stats st;
  ASSERT_EQ_INT(run_sweep(s, ref, 1, 0, &st), ISO_OK);
  ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
  size_t len = 0;
  char *text = read_all(jp, &len);
  size_t start[7] = {0}, n = 0; /* where each line starts, and the end */
  for (size_t k = 0; text && k < len && n < 6; k++)
    if (k == 0 || text[k - 1] == '\n')
      start[n++] = k;
  start[6] = len;
  ASSERT_EQ_INT(n, 6);
  for (size_t k = 0; n == 6 && k < 6; k++)
    if (!(start[k + 1] - start[k] > ((size_t)1 << 20)))
      FAILF("line %zu is %zu bytes: not longer than the 1 MiB buffer", k,
            start[k + 1] - start[k]);
  iso_journal *j = NULL;
  char msg[512];
  if (text && n == 6) {
    /* a duplicate of the first line at the end: counted once, the results
     * as they were */
    f = fopen(jp, "ab");
    ASSERT_TRUE(f && fwrite(text, 1, start[1], f) == start[1]);
    if (f)
      fclose(f);
    ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.resumed, 6);
    ASSERT_EQ_INT(st.ran, 0);
    same_results(a, ref);
    /* the last line cut 100 bytes before its end (its check and a part of
     * its JSON): 5 cases found, the file truncated to them */
    f = fopen(jp, "wb");
    ASSERT_TRUE(f && fwrite(text, 1, len - 100, f) == len - 100);
    if (f)
      fclose(f);
    ASSERT_EQ_INT(iso__journal_open(a, s, 0, &j, msg, sizeof msg), ISO_OK);
    if (j) {
      ASSERT_EQ_INT(iso__journal_count(j), 5);
      iso__journal_close(j);
    }
    ASSERT_EQ_INT((long long)file_bytes(a, "journal"), (long long)start[5]);
    ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.resumed, 5);
    ASSERT_EQ_INT(st.ran, 1);
    same_results(a, ref);
    /* one byte of the third line changed 1.1 MB from its start (past the
     * first read): lines 1 and 2 are found */
    size_t at = start[2] + 1100000;
    ASSERT_TRUE(at < start[3] - 100);
    text[at] = text[at] == '1' ? '2' : '1';
    f = fopen(jp, "wb");
    ASSERT_TRUE(f && fwrite(text, 1, len, f) == len);
    if (f)
      fclose(f);
    ASSERT_EQ_INT(iso__journal_open(a, s, 0, &j, msg, sizeof msg), ISO_OK);
    if (j) {
      ASSERT_EQ_INT(iso__journal_count(j), 2);
      iso__journal_close(j);
    }
    ASSERT_EQ_INT(run_sweep(s, a, 2, 0, &st), ISO_OK);
    ASSERT_EQ_INT(st.resumed, 2);
    same_results(a, ref);
  }
  free(text);
  iso_sweep_free(s);
  tmp_clean();
}

/* A mode the parameters do not move has values within rounding of each
 * other (55.039061062631546 and ...554 Hz): its histogram and scatter axes
 * must still be drawn (PLplot's svg device used to loop forever on them). */
static void pictures_of_a_constant_mode(void)
{
  const char *dir = tmp_dir();
  enum { N = 12 };
  double v[6][N], x[N];
  const double *f[6];
  for (int j = 0; j < 6; j++) {
    for (int i = 0; i < N; i++)
      v[j][i] = j == 2 ? 55.039061062631546 + 8e-15 * (i % 3) : 10.0 * (j + 1) + 0.37 * i;
    f[j] = v[j];
  }
  for (int i = 0; i < N; i++)
    x[i] = i < N / 2 ? 4.5 : nextafter(4.5, 5.0);
  char h[1024], sc[1024];
  path_of(h, sizeof h, dir, "h.svg");
  path_of(sc, sizeof sc, dir, "s.svg");
  ASSERT_EQ_INT(iso__plot_sweep_histograms(h, f, N, "constant f3"), ISO_OK);
  ASSERT_EQ_INT(iso__plot_sweep_scatter(sc, x, f, N, "x", 100), ISO_OK);
  ASSERT_TRUE(access(h, F_OK) == 0 && access(sc, F_OK) == 0);
  tmp_clean();
}

static const test_case cases[] = {
    {"number_format_matches_printf", number_format_matches_printf},
    {"rows_identical_for_any_thread_count", rows_identical_for_any_thread_count},
    {"optimize_rows_identical", optimize_rows_identical},
    {"stop_then_resume", stop_then_resume},
    {"optimize_stop_then_resume", optimize_stop_then_resume},
    {"finished_case_written_without_waiting", finished_case_written_without_waiting},
    {"directory_lock_refuses_a_second_holder", directory_lock_refuses_a_second_holder},
    {"foreign_directory_refused_user_files_kept", foreign_directory_refused_user_files_kept},
    {"torn_journal_lines_rerun", torn_journal_lines_rerun},
    {"changed_sweep_refused_unless_restart", changed_sweep_refused_unless_restart},
    {"failed_cases_recorded", failed_cases_recorded},
    {"response_columns", response_columns},
    {"yield_of_one_spring", yield_of_one_spring},
    {"wilson_interval_known_values", wilson_interval_known_values},
    {"corners_scale_frequencies", corners_scale_frequencies},
    {"baseline_lists_changed_cases", baseline_lists_changed_cases},
    {"pictures_of_a_constant_mode", pictures_of_a_constant_mode},
    {"baseline_check_refuses_and_warns", baseline_check_refuses_and_warns},
    {"estimate_matches_written_bytes", estimate_matches_written_bytes},
    {"estimate_of_a_huge_sweep", estimate_of_a_huge_sweep},
    {"journal_resume_memory_bounded", journal_resume_memory_bounded},
    {"journal_long_lines", journal_long_lines},
};

TEST_MAIN(cases)
