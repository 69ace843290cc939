/*
 * version.c - iso_version(): the version of the library a program runs
 * with, from the generated isolayout/version.h (project(VERSION) in
 * CMakeLists.txt is the only place the version is written).
 */
#include "isolayout/version.h"

const char *iso_version(void) { return ISO_VERSION_STRING; }
