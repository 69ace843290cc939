/*
 * report_int.h - helpers the report writers share (not API): JSON values
 * and the warning callback of a report run.
 */
#ifndef ISOLAYOUT_REPORT_INT_H
#define ISOLAYOUT_REPORT_INT_H

#include <stddef.h>
#include <stdio.h>

/* A JSON string: quotes, backslashes and control bytes escaped; "</" is
 * written "<\/" so the value may sit inside an HTML <script> block. */
void iso__json_string(FILE *f, const char *s);
/* %.17g, or null for a non-finite number. */
void iso__json_number(FILE *f, double v);
/* [v0, v1, ...] with iso__json_number. */
void iso__json_array(FILE *f, const double *v, size_t n);
/* s with &, <, >, " and ' as HTML entities. */
void iso__html_text(FILE *f, const char *s);

#endif
