/*
 * test_outdir.c - output directories (isolayout/outdir.h): safe names from
 * hostile input names, symlinks planted at every name a run writes (the
 * targets never change), the lock, foreign directories, --force and
 * --restart, pruning of the previous run's files, and a failed run that
 * leaves nothing.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <stdarg.h>
#include <sys/stat.h>
#include <unistd.h>

#include "isolayout/outdir.h"
#include "outdir_int.h"
#include "test.h"

static char tmp_root[1024];

static int rm_entry(const char *p, const struct stat *sb, int flag, struct FTW *ftw)
{
  (void)sb, (void)flag, (void)ftw;
  return remove(p);
}

static const char *tmp_dir(void)
{
  const char *base = getenv("TMPDIR");
  snprintf(tmp_root, sizeof tmp_root, "%s/isooutXXXXXX", base && *base ? base : "/tmp");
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

static void write_file(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  if (!f) {
    FAILF("cannot write %s", path);
    return;
  }
  fputs(text, f);
  fclose(f);
}

/* The whole file as text (static buffer), "" when missing. */
static const char *slurp(const char *path)
{
  static char buf[4096];
  buf[0] = '\0';
  FILE *f = fopen(path, "r");
  if (!f)
    return buf;
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = '\0';
  fclose(f);
  return buf;
}

static int is_regular(const char *path)
{
  struct stat sb;
  return lstat(path, &sb) == 0 && S_ISREG(sb.st_mode);
}

/* Entries of dir other than "." and ".." whose name starts with prefix. */
static int count_entries(const char *dir, const char *prefix)
{
  DIR *d = opendir(dir);
  if (!d)
    return -1;
  int n = 0;
  for (struct dirent *e; (e = readdir(d)) != NULL;)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") &&
        strncmp(e->d_name, prefix, strlen(prefix)) == 0)
      n++;
  closedir(d);
  return n;
}

static iso_outdir *open_ok(const char *path, unsigned flags)
{
  iso_outdir *od = NULL;
  char msg[512];
  iso_status st = iso_outdir_open(path, flags, &od, msg, sizeof msg);
  if (st != ISO_OK)
    FAILF("iso_outdir_open(%s): %s: %s", path, iso_status_name(st), msg);
  return od;
}

/* ---- names -------------------------------------------------------------------- */

/* Names from input files become one safe component each; distinct names
 * stay distinct (also without case), the same name keeps its stem. */
static void stems_of_hostile_names(void)
{
  const char *dir = tmp_dir();
  char d[1100];
  path_of(d, sizeof d, dir, "out");
  iso_outdir *od = open_ok(d, 0);
  if (!od)
    goto done;
  static const char *const raw[] = {
      "../../../../tmp/x/pwned", "..", ".", "", "a/b", "a_b", "A_B", "*.kz", ".hidden",
      "tab\there", "\xc3\xa9t\xc3\xa9", "random z", "random_z",
  };
  enum { N = sizeof raw / sizeof raw[0] };
  char stem[N][ISO_OUTDIR_NAME_MAX + 1];
  for (int i = 0; i < N; i++) {
    ASSERT_EQ_INT(iso_outdir_stem(od, raw[i], stem[i], sizeof stem[i]), ISO_OK);
    ASSERT_TRUE(stem[i][0] != '\0' && stem[i][0] != '.');
    ASSERT_TRUE(strchr(stem[i], '/') == NULL);
    for (const char *p = stem[i]; *p; p++)
      ASSERT_TRUE((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
                  (*p >= '0' && *p <= '9') || *p == '.' || *p == '_' || *p == '-');
    for (int k = 0; k < i; k++)
      if (strcasecmp(stem[i], stem[k]) == 0)
        FAILF("'%s' and '%s' share the stem '%s'", raw[i], raw[k], stem[i]);
  }
  ASSERT_TRUE(strcmp(stem[7], "all.kz") == 0);
  ASSERT_TRUE(strcmp(stem[11], "random_z") == 0); /* the first one keeps the plain stem */
  ASSERT_TRUE(strcmp(stem[12], "random_z-2") == 0);
  char again[ISO_OUTDIR_NAME_MAX + 1];
  ASSERT_EQ_INT(iso_outdir_stem(od, raw[0], again, sizeof again), ISO_OK);
  ASSERT_TRUE(strcmp(again, stem[0]) == 0);
  /* a long name is cut and given a hash: two long names that share the
   * first 150 bytes still differ */
  char l1[600], l2[600];
  memset(l1, 'x', 599);
  l1[599] = '\0';
  memcpy(l2, l1, sizeof l2);
  l2[598] = 'y';
  char s1[ISO_OUTDIR_NAME_MAX + 1], s2[ISO_OUTDIR_NAME_MAX + 1];
  ASSERT_EQ_INT(iso_outdir_stem(od, l1, s1, sizeof s1), ISO_OK);
  ASSERT_EQ_INT(iso_outdir_stem(od, l2, s2, sizeof s2), ISO_OK);
  ASSERT_TRUE(strlen(s1) < ISO_OUTDIR_NAME_MAX - 30 && strcmp(s1, s2) != 0);
  /* every stem makes a file inside the directory and nowhere else */
  for (int i = 0; i < N; i++) {
    char name[ISO_OUTDIR_NAME_MAX + 8];
    snprintf(name, sizeof name, "%.190s.csv", stem[i]);
    ASSERT_EQ_INT(iso_outdir_write(od, name, "1\n", 2), ISO_OK);
  }
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  ASSERT_EQ_INT(count_entries(d, ""), N + 1); /* and the manifest */
  ASSERT_EQ_INT(count_entries(dir, ""), 1);   /* nothing beside out/ */
done:
  tmp_clean();
}

/* Names that are not one plain component are refused, and nothing is
 * created for them. */
static void unsafe_names_refused(void)
{
  const char *dir = tmp_dir();
  char d[1100];
  path_of(d, sizeof d, dir, "out");
  iso_outdir *od = open_ok(d, 0);
  if (!od)
    goto done;
  static const char *const bad[] = {"../x", "a/b", ".hidden", "", "/etc/passwd", "..", "x\ny"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    iso_outfile *of = NULL;
    char path[2048];
    int fd = -1;
    ASSERT_EQ_INT(iso_outdir_write(od, bad[i], "x", 1), ISO_EINVAL);
    ASSERT_EQ_INT(iso_outdir_begin(od, bad[i], &of), ISO_EINVAL);
    ASSERT_TRUE(of == NULL);
    ASSERT_EQ_INT(iso_outdir_claim(od, bad[i], path, sizeof path), ISO_EINVAL);
    ASSERT_EQ_INT(iso_outdir_append(od, bad[i], 0, &fd), ISO_EINVAL);
  }
  char big[ISO_OUTDIR_NAME_MAX + 2];
  memset(big, 'n', sizeof big - 1);
  big[sizeof big - 1] = '\0';
  ASSERT_EQ_INT(iso_outdir_write(od, big, "x", 1), ISO_EINVAL);
  ASSERT_EQ_INT(iso_outdir_close(od, 0, NULL, 0), ISO_OK);
  ASSERT_TRUE(access(d, F_OK) != 0); /* made by this run, nothing written: gone */
  ASSERT_EQ_INT(count_entries(dir, ""), 0);
done:
  tmp_clean();
}

/* ---- symlinks ------------------------------------------------------------------ */

/* A symlink at a name a run writes is replaced by the file, never followed;
 * one at the journal's name or at the manifest is refused; the targets
 * keep their bytes. */
static void planted_symlinks_never_followed(void)
{
  const char *dir = tmp_dir();
  char d[1100], target[1100], link[2300];
  path_of(d, sizeof d, dir, "out");
  path_of(target, sizeof target, dir, "precious.txt");
  ASSERT_TRUE(mkdir(d, 0777) == 0);
  write_file(target, "precious\n");
  /* a first run makes the names the directory's own */
  static const char *const names[] = {"report.md", "best.yaml", "layout.svg", "journal"};
  iso_outdir *od = open_ok(d, 0);
  if (!od)
    goto done;
  for (int i = 0; i < 3; i++)
    ASSERT_EQ_INT(iso_outdir_write(od, names[i], "old\n", 4), ISO_OK);
  int fd = -1;
  ASSERT_EQ_INT(iso_outdir_append(od, "journal", 0, &fd), ISO_OK);
  if (fd >= 0)
    close(fd);
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  for (int i = 0; i < 4; i++) {
    path_of(link, sizeof link, d, names[i]);
    unlink(link);
    ASSERT_TRUE(symlink(target, link) == 0);
  }
  od = open_ok(d, 0);
  if (!od)
    goto done;
  /* each way of writing: whole, streamed, by path (pictures) */
  ASSERT_EQ_INT(iso_outdir_write(od, "report.md", "new\n", 4), ISO_OK);
  iso_outfile *of = NULL;
  ASSERT_EQ_INT(iso_outdir_begin(od, "best.yaml", &of), ISO_OK);
  if (of) {
    fputs("new\n", iso_outfile_stream(of));
    ASSERT_EQ_INT(iso_outfile_end(of, 1), ISO_OK);
  }
  char pic[2300];
  ASSERT_EQ_INT(iso_outdir_claim(od, "layout.svg", pic, sizeof pic), ISO_OK);
  ASSERT_EQ_INT(iso__file_replace(pic, "new\n", 4), ISO_OK);
  ASSERT_EQ_INT(iso_outdir_append(od, "journal", 0, &fd), ISO_EIO);
  ASSERT_TRUE(strstr(iso_outdir_message(od), "symbolic link") != NULL);
  /* symlinks at the temporary names this process is about to use */
  char tmpl[2300];
  for (int k = 0; k < 60; k++) { /* the next ones; open_temp tries 100 */
    snprintf(tmpl, sizeof tmpl, "%s/.summary.md.%ld.%d.tmp", d, (long)getpid(), k);
    symlink(target, tmpl);
  }
  ASSERT_EQ_INT(iso_outdir_write(od, "summary.md", "new\n", 4), ISO_OK);
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  ASSERT_TRUE(strcmp(slurp(target), "precious\n") == 0);
  for (int i = 0; i < 3; i++) {
    path_of(link, sizeof link, d, names[i]);
    ASSERT_TRUE(is_regular(link));
    ASSERT_TRUE(strcmp(slurp(link), "new\n") == 0);
  }
  /* a manifest or a lock that is a symlink: refused, target unchanged */
  char man[1200];
  path_of(man, sizeof man, d, ".isolayout");
  unlink(man);
  ASSERT_TRUE(symlink(target, man) == 0);
  char msg[512];
  ASSERT_EQ_INT(iso_outdir_open(d, ISO_OUTDIR_FORCE, &od, msg, sizeof msg), ISO_EEXIST);
  ASSERT_TRUE(strstr(msg, "symbolic link") != NULL);
  unlink(man);
  path_of(man, sizeof man, d, ".lock");
  ASSERT_TRUE(symlink(target, man) == 0);
  ASSERT_EQ_INT(iso_outdir_open(d, ISO_OUTDIR_FORCE, &od, msg, sizeof msg), ISO_EIO);
  ASSERT_TRUE(strstr(msg, ".lock") != NULL);
  ASSERT_TRUE(strcmp(slurp(target), "precious\n") == 0);
done:
  tmp_clean();
}

/* ---- ownership ------------------------------------------------------------------ */

/* One holder at a time; the lock file goes with the holder. */
static void lock_refuses_a_second_holder(void)
{
  const char *dir = tmp_dir();
  char d[1100], lock[1200];
  path_of(d, sizeof d, dir, "out");
  path_of(lock, sizeof lock, d, ".lock");
  iso_outdir *a = open_ok(d, 0), *b = NULL;
  char msg[512];
  ASSERT_EQ_INT(iso_outdir_open(d, ISO_OUTDIR_FORCE | ISO_OUTDIR_RESTART, &b, msg, sizeof msg),
                ISO_EBUSY);
  ASSERT_TRUE(b == NULL && strstr(msg, "in use by another isolayout run") != NULL);
  ASSERT_TRUE(a && iso_outdir_write(a, "x.txt", "1", 1) == ISO_OK);
  ASSERT_TRUE(access(lock, F_OK) == 0);
  ASSERT_EQ_INT(iso_outdir_close(a, 1, NULL, 0), ISO_OK);
  ASSERT_TRUE(access(lock, F_OK) != 0);
  b = open_ok(d, 0);
  ASSERT_EQ_INT(iso_outdir_close(b, 1, NULL, 0), ISO_OK);
  tmp_clean();
}

/* A directory holding a file isolayout did not write is refused as it is
 * (no lock left, nothing written); FORCE writes beside it; RESTART removes
 * what the manifest lists, and only that. */
static void foreign_directory_force_and_restart(void)
{
  const char *dir = tmp_dir();
  char d[1100], mine[1200], ours[1200], lock[1200];
  path_of(d, sizeof d, dir, "out");
  path_of(mine, sizeof mine, d, "results.csv"); /* a user's file with a name of ours */
  path_of(ours, sizeof ours, d, "summary.md");
  path_of(lock, sizeof lock, d, ".lock");
  ASSERT_TRUE(mkdir(d, 0777) == 0);
  write_file(mine, "the user's\n");
  iso_outdir *od = NULL;
  char msg[512];
  ASSERT_EQ_INT(iso_outdir_open(d, 0, &od, msg, sizeof msg), ISO_EEXIST);
  ASSERT_TRUE(strstr(msg, "'results.csv'") != NULL && strstr(msg, "--force") != NULL);
  ASSERT_TRUE(access(lock, F_OK) != 0);
  ASSERT_EQ_INT(count_entries(d, ""), 1);
  od = open_ok(d, ISO_OUTDIR_FORCE);
  ASSERT_TRUE(od && iso_outdir_write(od, "summary.md", "1\n", 2) == ISO_OK);
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  ASSERT_TRUE(strcmp(slurp(mine), "the user's\n") == 0);
  od = open_ok(d, ISO_OUTDIR_RESTART);
  ASSERT_TRUE(access(ours, F_OK) != 0);                      /* the last run's: removed */
  ASSERT_TRUE(strcmp(slurp(mine), "the user's\n") == 0);     /* not the run's: kept */
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  tmp_clean();
}

/* REPLACE: a run that ends well leaves its own files only; one that fails
 * leaves the previous files as they were.  A killed run's temporary file
 * is removed by the next run. */
static void replace_prunes_the_previous_run(void)
{
  const char *dir = tmp_dir();
  char d[1100], a[1200], b[1200], stale[1300];
  path_of(d, sizeof d, dir, "out");
  path_of(a, sizeof a, d, "a.txt");
  path_of(b, sizeof b, d, "b.txt");
  iso_outdir *od = open_ok(d, ISO_OUTDIR_REPLACE);
  ASSERT_TRUE(od && iso_outdir_write(od, "a.txt", "1\n", 2) == ISO_OK);
  ASSERT_TRUE(iso_outdir_write(od, "b.txt", "1\n", 2) == ISO_OK);
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  /* a killed run's temporary file goes (no process 4999999: past Linux's
   * largest pid); a live process's stays (this one's) */
  snprintf(stale, sizeof stale, "%s/.best.yaml.4999999.7.tmp", d);
  write_file(stale, "half a file");
  char live[1300];
  snprintf(live, sizeof live, "%s/.report.md.%ld.7.tmp", d, (long)getpid());
  write_file(live, "being written");
  od = open_ok(d, ISO_OUTDIR_REPLACE);
  ASSERT_TRUE(access(stale, F_OK) != 0);
  ASSERT_TRUE(access(live, F_OK) == 0);
  unlink(live);
  ASSERT_TRUE(od && iso_outdir_write(od, "a.txt", "2\n", 2) == ISO_OK);
  ASSERT_EQ_INT(iso_outdir_close(od, 0, NULL, 0), ISO_OK); /* failed */
  ASSERT_TRUE(access(b, F_OK) == 0);
  od = open_ok(d, ISO_OUTDIR_REPLACE);
  ASSERT_TRUE(od && iso_outdir_write(od, "a.txt", "3\n", 2) == ISO_OK);
  /* a dropped stream leaves the file before it */
  iso_outfile *of = NULL;
  ASSERT_EQ_INT(iso_outdir_begin(od, "a.txt", &of), ISO_OK);
  if (of) {
    fputs("4\n", iso_outfile_stream(of));
    ASSERT_EQ_INT(iso_outfile_end(of, 0), ISO_OK);
  }
  ASSERT_EQ_INT(iso_outdir_close(od, 1, NULL, 0), ISO_OK);
  ASSERT_TRUE(strcmp(slurp(a), "3\n") == 0);
  ASSERT_TRUE(access(b, F_OK) != 0);
  ASSERT_EQ_INT(count_entries(d, "."), 1); /* the manifest; no temporary file */
  tmp_clean();
}

/* A path that cannot be a directory is refused before anything is made. */
static void unusable_paths_refused(void)
{
  const char *dir = tmp_dir();
  char f[1100], under[1200];
  path_of(f, sizeof f, dir, "file");
  write_file(f, "x\n");
  path_of(under, sizeof under, f, "sub");
  iso_outdir *od = NULL;
  char msg[512];
  ASSERT_EQ_INT(iso_outdir_open(f, 0, &od, msg, sizeof msg), ISO_EINVAL);
  ASSERT_TRUE(strstr(msg, "not a directory") != NULL);
  ASSERT_EQ_INT(iso_outdir_open("/dev/null", 0, &od, msg, sizeof msg), ISO_EINVAL);
  ASSERT_EQ_INT(iso_outdir_open(under, 0, &od, msg, sizeof msg), ISO_EIO);
  ASSERT_TRUE(strstr(msg, "cannot create") != NULL);
  ASSERT_EQ_INT(iso_outdir_open("", 0, &od, msg, sizeof msg), ISO_EINVAL);
  ASSERT_EQ_INT(iso_outdir_open(NULL, 0, &od, msg, sizeof msg), ISO_EINVAL);
  char longp[ISO_OUTDIR_PATH_MAX + 10];
  memset(longp, 'p', sizeof longp - 1);
  longp[sizeof longp - 1] = '\0';
  ASSERT_EQ_INT(iso_outdir_open(longp, 0, &od, msg, sizeof msg), ISO_EINVAL);
  ASSERT_TRUE(strcmp(slurp(f), "x\n") == 0);
  ASSERT_EQ_INT(iso_outdir_close(NULL, 1, NULL, 0), ISO_OK);
  ASSERT_EQ_INT(iso_outfile_end(NULL, 1), ISO_OK);
  tmp_clean();
}

/* Many threads writing files through one handle: every file whole, the
 * manifest lists each once. */
#include <pthread.h>
static iso_outdir *shared_od;
static void *writer(void *arg)
{
  int t = (int)(intptr_t)arg;
  for (int k = 0; k < 20; k++) {
    char name[64], text[64];
    snprintf(name, sizeof name, "t%d_%d.txt", t, k);
    int n = snprintf(text, sizeof text, "%d %d\n", t, k);
    if (iso_outdir_write(shared_od, name, text, (size_t)n) != ISO_OK)
      return (void *)1;
  }
  return NULL;
}

static void threads_share_a_directory(void)
{
  const char *dir = tmp_dir();
  char d[1100], man[1200];
  path_of(d, sizeof d, dir, "out");
  path_of(man, sizeof man, d, ".isolayout");
  shared_od = open_ok(d, 0);
  if (!shared_od)
    goto done;
  pthread_t th[4];
  for (int t = 0; t < 4; t++)
    pthread_create(&th[t], NULL, writer, (void *)(intptr_t)t);
  for (int t = 0; t < 4; t++) {
    void *r;
    pthread_join(th[t], &r);
    ASSERT_TRUE(r == NULL);
  }
  ASSERT_EQ_INT(iso_outdir_close(shared_od, 1, NULL, 0), ISO_OK);
  ASSERT_EQ_INT(count_entries(d, "t"), 80);
  const char *m = slurp(man);
  int lines = 0;
  for (const char *p = m; *p; p++)
    lines += *p == '\n';
  ASSERT_EQ_INT(lines, 81); /* the head line and 80 names */
done:
  tmp_clean();
}

static const test_case cases[] = {
    {"stems_of_hostile_names", stems_of_hostile_names},
    {"unsafe_names_refused", unsafe_names_refused},
    {"planted_symlinks_never_followed", planted_symlinks_never_followed},
    {"lock_refuses_a_second_holder", lock_refuses_a_second_holder},
    {"foreign_directory_force_and_restart", foreign_directory_force_and_restart},
    {"replace_prunes_the_previous_run", replace_prunes_the_previous_run},
    {"unusable_paths_refused", unusable_paths_refused},
    {"threads_share_a_directory", threads_share_a_directory},
};

TEST_MAIN(cases)
