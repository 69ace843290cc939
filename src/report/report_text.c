/*
 * report_text.c - the small writers every report shares: JSON values
 * (RFC 8259; public, isolayout/report.h, so that the CLI's JSON is written
 * by the same code) and HTML text (entities for the five characters that
 * can end an element or an attribute).
 */
#include <math.h>
#include <stdio.h>

#include "report_int.h"

void iso_report_json_string(FILE *f, const char *s)
{
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p == '"' || *p == '\\')
      fprintf(f, "\\%c", *p);
    else if (*p < 0x20)
      fprintf(f, "\\u%04x", *p);
    else if (*p == '/' && p != (const unsigned char *)s && p[-1] == '<')
      fputs("\\/", f); /* "</script>" cannot end an HTML script block */
    else
      fputc(*p, f);
  }
  fputc('"', f);
}

void iso_report_json_number(FILE *f, double v)
{
  if (isfinite(v))
    fprintf(f, "%.17g", v);
  else
    fputs("null", f);
}

void iso_report_json_array(FILE *f, const double *v, size_t n)
{
  fputc('[', f);
  for (size_t i = 0; i < n; i++) {
    if (i)
      fputs(", ", f);
    iso_report_json_number(f, v[i]);
  }
  fputc(']', f);
}

iso_status iso__report_text_write(iso_outdir *od, const char *name, const char *text, size_t n)
{
  iso_outfile *of = NULL;
  iso_status st = iso_outdir_begin(od, name, &of);
  if (st != ISO_OK)
    return st; /* ISO_EIO, or ISO_ENOMEM */
  fwrite(text, 1, n, iso_outfile_stream(of));
  return iso_outfile_end(of, 1); /* ISO_EIO, or ISO_ENOMEM */
}

void iso__html_text(FILE *f, const char *s)
{
  for (const char *p = s; *p; p++) {
    switch (*p) {
    case '&': fputs("&amp;", f); break;
    case '<': fputs("&lt;", f); break;
    case '>': fputs("&gt;", f); break;
    case '"': fputs("&quot;", f); break;
    case '\'': fputs("&#39;", f); break;
    default: fputc(*p, f);
    }
  }
}
