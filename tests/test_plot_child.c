/*
 * test_plot_child.c - pictures are drawn in a child process
 * (src/report/plot_child.c): what the child draws reaches the file; a
 * child that crashes, fails or hangs gives ISO_EIO, no file, and the
 * parent carries on (a hang is killed at the time limit); the histogram
 * of two values on which PLplot once hung finishes.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "plot_int.h"
#include "test.h"

static char dir[] = "/tmp/isolayout-plot-child-XXXXXX";

static const char *path_in_dir(const char *name)
{
  static char path[256];
  if (strstr(dir, "XXXXXX") && !mkdtemp(dir))
    FAILF("mkdtemp failed");
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return path;
}

static int exists(const char *path)
{
  struct stat st;
  return stat(path, &st) == 0;
}

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static iso_status draw_text(const char *path, const void *args)
{
  const char *text = args;
  return iso__pic_deliver(path, text, strlen(text));
}

static iso_status draw_crash(const char *path, const void *args)
{
  (void)path;
  (void)args;
  raise(SIGSEGV);
  return ISO_OK;
}

static iso_status draw_hang(const char *path, const void *args)
{
  (void)path;
  (void)args;
  for (;;)
    pause();
  return ISO_OK;
}

static iso_status draw_fail(const char *path, const void *args)
{
  (void)path;
  (void)args;
  return ISO_ENOMEM;
}

static void picture_reaches_file(void)
{
  const char *p = path_in_dir("ok.svg");
  ASSERT_EQ_INT(iso__pic_isolated(p, draw_text, "<svg>drawn in the child</svg>\n"), ISO_OK);
  FILE *f = fopen(p, "r");
  char buf[64] = "";
  if (f) {
    if (!fgets(buf, sizeof buf, f))
      buf[0] = 0;
    fclose(f);
  }
  ASSERT_TRUE(strcmp(buf, "<svg>drawn in the child</svg>\n") == 0);
}

static void crash_is_eio(void)
{
  const char *p = path_in_dir("crash.svg");
  ASSERT_EQ_INT(iso__pic_isolated(p, draw_crash, NULL), ISO_EIO);
  ASSERT_TRUE(!exists(p));
}

static void failure_passed_on(void)
{
  const char *p = path_in_dir("fail.svg");
  ASSERT_EQ_INT(iso__pic_isolated(p, draw_fail, NULL), ISO_ENOMEM);
  ASSERT_TRUE(!exists(p));
}

static void hang_is_killed(void)
{
  const char *p = path_in_dir("hang.svg");
  double t0 = now();
  ASSERT_EQ_INT(iso__pic_isolated_for(p, draw_hang, NULL, 0.5), ISO_EIO);
  double dt = now() - t0;
  if (!(dt >= 0.45 && dt < 5.0))
    FAILF("the hung child was reaped after %.3f s (limit 0.5 s)", dt);
  ASSERT_TRUE(!exists(p));
}

/* PLplot once hung on a sweep's histogram of two values (issue 12); in a
 * child it can at worst cost the time limit. */
static void two_value_histogram(void)
{
  const char *p = path_in_dir("hist.svg");
  double v[2] = {31.002, 31.002 + 1e-13};
  const double *f[6] = {v, v, v, v, v, v};
  double t0 = now();
  iso_status st = iso__plot_sweep_histograms(p, f, 2, "two values");
  double dt = now() - t0;
  if (st != ISO_OK && st != ISO_EIO)
    FAILF("status %s", iso_status_name(st));
  if (dt > ISO_PICTURE_SECONDS + 5)
    FAILF("took %.1f s", dt);
  ASSERT_TRUE((st == ISO_OK) == exists(p));
}

static const test_case cases[] = {
    {"picture_reaches_file", picture_reaches_file},
    {"crash_is_eio", crash_is_eio},
    {"failure_passed_on", failure_passed_on},
    {"hang_is_killed", hang_is_killed},
    {"two_value_histogram", two_value_histogram},
};

int main(int argc, char **argv)
{
  int rc = test_main(cases, sizeof cases / sizeof cases[0], argc, argv);
  if (!strstr(dir, "XXXXXX")) {
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
      rc = 1;
  }
  return rc;
}
