/*
 * oom_shim.c - LD_PRELOAD allocator shim for scripts/oom-cli.sh: the k-th
 * call of malloc/calloc/realloc in the process (every library's, not only
 * isolayout's) returns NULL with errno ENOMEM.
 *   OOM_FAIL_AT=k    the allocation to fail (0 or unset: none, count only)
 *   OOM_REPORT=PATH  at exit, "COUNT FAILED" is written there: the number
 *                    of allocations seen and whether the k-th was reached
 * The real functions come from dlsym(RTLD_NEXT); the few allocations dlsym
 * itself makes before they are known are served from a static pool.
 * Counting is for single-threaded commands (a drawing child counts on
 * from its parent's count).  A crash (SIGSEGV, SIGBUS, SIGABRT) prints its
 * stack (function names of the shared libraries) to stderr and exits
 * 128 + signal, so scripts/oom-cli.sh can say where it happened.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <execinfo.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void *(*real_malloc)(size_t);
static void *(*real_calloc)(size_t, size_t);
static void *(*real_realloc)(void *, size_t);
static void (*real_free)(void *);
static long count, fail_at = -1, failed;
static int resolving;
static char pool[65536];
static size_t pool_used;

static void *pool_alloc(size_t n)
{
  n = (n + 15) & ~(size_t)15;
  if (pool_used + n > sizeof pool)
    return NULL;
  void *p = pool + pool_used;
  pool_used += n;
  return p;
}

static void resolve(void)
{
  if (real_malloc || resolving)
    return;
  resolving = 1;
  real_malloc = (void *(*)(size_t))dlsym(RTLD_NEXT, "malloc");
  real_calloc = (void *(*)(size_t, size_t))dlsym(RTLD_NEXT, "calloc");
  real_realloc = (void *(*)(void *, size_t))dlsym(RTLD_NEXT, "realloc");
  real_free = (void (*)(void *))dlsym(RTLD_NEXT, "free");
  const char *k = getenv("OOM_FAIL_AT");
  fail_at = k ? atol(k) : 0;
  resolving = 0;
}

static int fail_now(void)
{
  if (fail_at < 0)
    return 0;
  count++;
  if (fail_at > 0 && count == fail_at) {
    failed = 1;
    errno = ENOMEM;
    return 1;
  }
  return 0;
}

void *malloc(size_t n)
{
  resolve();
  if (!real_malloc)
    return pool_alloc(n);
  return fail_now() ? NULL : real_malloc(n);
}

void *calloc(size_t k, size_t n)
{
  resolve();
  if (!real_calloc) {
    void *p = n && k > (size_t)-1 / n ? NULL : pool_alloc(k * n);
    if (p)
      memset(p, 0, k * n);
    return p;
  }
  return fail_now() ? NULL : real_calloc(k, n);
}

void *realloc(void *p, size_t n)
{
  resolve();
  if ((char *)p >= pool && (char *)p < pool + sizeof pool) {
    void *q = malloc(n);
    if (q)
      memcpy(q, p, n < (size_t)(pool + sizeof pool - (char *)p) ? n : (size_t)(pool + sizeof pool - (char *)p));
    return q;
  }
  return fail_now() ? NULL : real_realloc(p, n);
}

void free(void *p)
{
  if ((char *)p >= pool && (char *)p < pool + sizeof pool)
    return;
  resolve();
  if (real_free)
    real_free(p);
}

static void on_crash(int sig)
{
  void *frames[32];
  static const char head[] = "oom_shim: crashed, stack:\n";
  if (write(2, head, sizeof head - 1) < 0)
    _exit(128 + sig);
  backtrace_symbols_fd(frames, backtrace(frames, 32), 2);
  _exit(128 + sig);
}

__attribute__((constructor)) static void install(void)
{
  void *frame[1];
  backtrace(frame, 1); /* loads libgcc's unwinder now, not in the handler */
  signal(SIGSEGV, on_crash);
  signal(SIGBUS, on_crash);
  signal(SIGABRT, on_crash);
}

__attribute__((destructor)) static void report(void)
{
  const char *path = getenv("OOM_REPORT");
  if (!path)
    return;
  char line[64];
  int n = snprintf(line, sizeof line, "%ld %ld\n", count, failed);
  int fd = open(path, O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    if (write(fd, line, (size_t)n) < 0)
      n = 0;
    close(fd);
  }
}
