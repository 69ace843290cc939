/*
 * main.c - the isolayout command: dispatch to a subcommand by table.
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

typedef struct command {
  const char *name;
  int (*run)(int argc, char **argv);
  const char *usage;
} command;

static const command commands[] = {
    {"modes", cmd_modes, "modes FILE [--json] [--frame model|principal|tra|NAME] [--out DIR]  natural frequencies, mode shapes, KED (DIR: report.md, report.html)"},
    {"check", cmd_check, "check FILE                  validate a problem file only"},
    {"frf", cmd_frf,
     "frf FILE --input x|y|z|fx|fy|fz|mx|my|mz [--load-at X,Y,Z] [--forces] [--fmin F]\n"
     "                  [--fmax F] [--points N] [--at X,Y,Z]... [--csv|--json]\n"
     "                              acceleration transmissibility for base input, the response\n"
     "                              per unit load, the forces into the structure"},
    {"optimize", cmd_optimize,
     "optimize FILE [--out DIR] [--json] [--algorithm NAME] [--max-evaluations N]\n"
     "                  [--seed S] [--max-seconds T] [--force] [--restart]\n"
     "                              search the design section"},
    {"pareto", cmd_pareto,
     "pareto FILE --points N [--out DIR] [--algorithm NAME] [--max-evaluations N]\n"
     "                  [--seed S] [--max-seconds T] [--force] [--restart]\n"
     "                              the trade-off between two objectives (epsilon-constraint)"},
    {"response", cmd_response,
     "response FILE [--environment NAME] [--at X,Y,Z]... [--json] [--out DIR]\n"
     "                  [--force] [--restart]\n"
     "                              responses to the environments, with isolator limits"},
    {"sweep", cmd_sweep,
     "sweep FILE [--out DIR] [--jobs N] [--restart] [--force] [--baseline DIR2] [--check]\n"
     "                  [--yes] [--max-bytes SIZE]\n"
     "                              run every case of a sweep file (resumable)"},
    {"tolerance", cmd_tolerance,
     "tolerance FILE --relative R [--samples N] [--seed S] [--uniform] [--out DIR] [--jobs N]\n"
     "                  [--restart] [--force] [--baseline DIR2] [--yes] [--max-bytes SIZE]\n"
     "                              yield of a problem under isolator stiffness tolerances"},
    {"bench", cmd_bench, "bench FILE [--evaluations N] [--json]   modal solutions per second"},
};

static void usage(FILE *f)
{
  fprintf(f, "isolayout %s - vibration isolator layout design\n\nusage:\n", iso_version());
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    fprintf(f, "  isolayout %s\n", commands[i].usage);
  fprintf(f, "\nExit status: 0 ok, 1 goals unmet, 2 bad input or usage, 3 numerical failure.\n");
}

int main(int argc, char **argv)
{
  if (argc < 2 || !strcmp(argv[1], "help") || !strcmp(argv[1], "--help") ||
      !strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? CLI_BAD_INPUT : CLI_OK;
  }
  if (!strcmp(argv[1], "--version")) {
    printf("isolayout %s\n", iso_version());
    return CLI_OK;
  }
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (!strcmp(argv[1], commands[i].name))
      return commands[i].run(argc - 1, argv + 1);
  fprintf(stderr, "isolayout: error: unknown command '%s'\n\n", argv[1]);
  usage(stderr);
  return CLI_BAD_INPUT;
}
