/*
 * status.c - names and messages of the status codes (see status.h).
 */
#include "isolayout/status.h"

const char *iso_status_name(int status)
{
  switch (status) {
#define XX(name, value, text)                                                  \
  case value:                                                                  \
    return "ISO_" #name;
    ISO_STATUS_MAP(XX)
#undef XX
  }
  return "ISO_UNKNOWN";
}

const char *iso_strerror(int status)
{
  switch (status) {
#define XX(name, value, text)                                                  \
  case value:                                                                  \
    return text;
    ISO_STATUS_MAP(XX)
#undef XX
  }
  return "unknown status";
}
