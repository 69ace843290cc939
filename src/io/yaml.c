/*
 * yaml.c - build a position-carrying tree from libyaml's parse events
 * (see yaml_int.h).  Nodes and scalar text live in one arena freed at once.
 */
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <yaml.h>

#include "yaml_int.h"

typedef struct block {
  struct block *next;
  size_t used, size;
  /* data follows, max_align_t aligned */
} block;

struct ytree {
  block *blocks;
  size_t n_nodes;
  ynode *root;
  ynode *containers; /* every SEQ and MAP, linked through ->next */
};

static void *arena_alloc(ytree *t, size_t n)
{
  n = (n + 15) & ~(size_t)15;
  block *b = t->blocks;
  if (!b || b->size - b->used < n) {
    size_t size = n > 65536 ? n : 65536;
    b = malloc(sizeof(block) + 16 + size);
    if (!b)
      return NULL;
    b->size = size;
    b->used = 0;
    b->next = t->blocks;
    t->blocks = b;
  }
  char *base = (char *)b + ((sizeof(block) + 15) & ~(size_t)15);
  void *p = base + b->used;
  b->used += n;
  return p;
}

/* Makes room for need item pointers without losing the array on failure. */
static int reserve(ynode *parent, size_t need)
{
  if (need <= parent->cap)
    return 0;
  size_t cap = parent->cap ? 2 * parent->cap : 8;
  while (cap < need)
    cap *= 2;
  ynode **p = realloc(parent->item, cap * sizeof *p);
  if (!p)
    return -1;
  parent->item = p;
  parent->cap = cap;
  return 0;
}

void iso__ytree_free(ytree *t)
{
  if (!t)
    return;
  for (ynode *c = t->containers; c; c = c->next)
    free(c->item);
  block *b = t->blocks;
  while (b) {
    block *next = b->next;
    free(b);
    b = next;
  }
  free(t);
}

const ynode *iso__ytree_root(const ytree *t) { return t->root; }

static void set_diag(iso_diag *d, int line, int col, const char *fmt, ...) ISO_PRINTF(4, 5);
static void set_diag(iso_diag *d, int line, int col, const char *fmt, ...)
{
  va_list ap;
  d->line = line;
  d->column = col;
  va_start(ap, fmt);
  vsnprintf(d->message, sizeof d->message, fmt, ap);
  va_end(ap);
}

/* Lines in text as YAML counts them (a last line without a newline too). */
/* A building frame: the open container and, for mappings, a pending key. */
typedef struct frame {
  ynode *node;
  ynode *key;
} frame;

static int attach(ytree *t, frame *stack, int depth, ynode *child)
{
  if (depth == 0) {
    t->root = child;
    return 0;
  }
  frame *f = &stack[depth - 1];
  ynode *p = f->node;
  if (p->kind == YN_SEQ) {
    if (reserve(p, p->n + 1))
      return -1;
    p->item[p->n++] = child;
    return 0;
  }
  if (!f->key) { /* a key; its value comes next */
    f->key = child;
    return 0;
  }
  if (reserve(p, 2 * p->n + 2))
    return -1;
  p->item[2 * p->n] = f->key;
  p->item[2 * p->n + 1] = child;
  p->n++;
  f->key = NULL;
  return 0;
}

/* A libyaml mark (0-based line or column) as a 1-based int. */
static int one_based(size_t v) { return v < (size_t)INT_MAX ? (int)v + 1 : INT_MAX; }

/* Where an event starts, 1-based.  libyaml's start mark is a node's first
 * character: the quote of a quoted scalar, the '*' of an alias, the '&' or
 * '!' of a node with an anchor or a tag.  An empty plain scalar (a key with
 * nothing after its ':', a "-" alone) is marked where its text would have
 * been; it takes the position of the key it is the value of, or of its
 * sequence, which is what a "got null" diagnostic should point at. */
static void event_position(const yaml_event_t *ev, const frame *stack, int depth, int *line,
                           int *col)
{
  if (ev->type == YAML_SCALAR_EVENT && ev->data.scalar.length == 0 &&
      ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE) {
    const frame *f = depth > 0 ? &stack[depth - 1] : NULL;
    const ynode *at = f ? (f->key ? f->key : f->node) : NULL;
    *line = at ? at->line : 1;
    *col = at ? at->col : 1;
    return;
  }
  *line = one_based(ev->start_mark.line);
  *col = one_based(ev->start_mark.column);
}

static ynode *new_node(ytree *t, ynode_kind kind, int line, int col)
{
  ynode *n = arena_alloc(t, sizeof *n);
  if (!n)
    return NULL;
  memset(n, 0, sizeof *n);
  n->kind = kind;
  n->line = line;
  n->col = col;
  t->n_nodes++;
  if (kind != YN_SCALAR) {
    n->next = t->containers;
    t->containers = n;
  }
  return n;
}

/* Length of the valid UTF-8 sequence at p (1..4), or 0 when it is not
 * one (overlong forms, surrogates and code points past U+10FFFF are not). */
static size_t utf8_length(const unsigned char *p, size_t left)
{
  unsigned c = p[0];
  size_t n;
  unsigned min;
  if (c < 0x80)
    return 1;
  if (c >= 0xc2 && c <= 0xdf)
    n = 2, min = 0x80;
  else if (c >= 0xe0 && c <= 0xef)
    n = 3, min = 0x800;
  else if (c >= 0xf0 && c <= 0xf4)
    n = 4, min = 0x10000;
  else
    return 0;
  if (left < n)
    return 0;
  unsigned cp = c & (0x3fu >> (n - 1));
  for (size_t i = 1; i < n; i++) {
    if ((p[i] & 0xc0) != 0x80)
      return 0;
    cp = (cp << 6) | (p[i] & 0x3fu);
  }
  if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
    return 0;
  return n;
}

/* The one check made before libyaml sees the text: that it is UTF-8.
 * libyaml checks too, but only as far as its parser has read, and it
 * reports a fault by byte offset alone, without a line or column and for
 * some faults without the byte; this reports the line, column and byte of
 * the first fault.  (The libfyaml era's other checks, of flow brackets
 * nested past the depth limit and of explicit keys, are gone: libyaml reads
 * at most about 1 KiB of tokens ahead of the event the builder refuses at
 * the depth limit, and parses "? key" correctly; tests/inputs
 * flow_brackets_3m and explicit_key_tab.)  OUT: *chars, the text's length
 * in characters as libyaml counts its marks' index (a leading byte order
 * mark is not counted), to tell an error at the end of the text. */
static int prescan(const char *text, size_t len, size_t *chars, iso_diag *diag)
{
  const unsigned char *p = (const unsigned char *)text;
  int line = 1, col = 1;
  size_t n_chars = 0;
  for (size_t i = 0; i < len; n_chars++) {
    size_t n = utf8_length(p + i, len - i);
    if (!n) {
      set_diag(diag, line, col, "the file is not valid UTF-8 text (byte 0x%02x)", p[i]);
      return -1;
    }
    if (p[i] == '\n') {
      line++;
      col = 1;
    } else {
      col++;
    }
    i += n;
  }
  if (len >= 3 && memcmp(text, "\xef\xbb\xbf", 3) == 0)
    n_chars--;
  *chars = n_chars;
  return 0;
}

/* The 1-based line and column of byte offset off (columns in characters,
 * as libyaml counts them: a leading byte order mark is not one). */
static void offset_position(const char *text, size_t len, size_t off, int *line, int *col)
{
  *line = 1;
  *col = 1;
  size_t i = len >= 3 && memcmp(text, "\xef\xbb\xbf", 3) == 0 ? 3 : 0;
  for (; i < off && i < len; i++) {
    if (text[i] == '\n') {
      ++*line;
      *col = 1;
    } else if (((unsigned char)text[i] & 0xc0) != 0x80) {
      ++*col;
    }
  }
}

/* The tree being built: its open mappings and sequences. */
typedef struct builder {
  ytree *t;
  frame stack[ISO_PROBLEM_MAX_DEPTH + 1];
  int depth, docs;
} builder;

/* A scalar event into the tree.  0; 1 after a diagnostic; -1 out of memory. */
static int add_scalar(builder *b, const yaml_event_t *ev, int line, int col, iso_diag *diag)
{
  yaml_scalar_style_t st = ev->data.scalar.style;
  /* Problem files have no use for block scalars: a value is a number, a
   * name or a path. */
  if (st == YAML_LITERAL_SCALAR_STYLE || st == YAML_FOLDED_SCALAR_STYLE) {
    set_diag(diag, line, col, "block scalars (| and >) are not supported in problem files");
    return 1;
  }
  size_t sl = ev->data.scalar.length;
  ynode *n = new_node(b->t, YN_SCALAR, line, col);
  if (!n || !(n->text = arena_alloc(b->t, sl + 1)))
    return -1;
  if (sl)
    memcpy(n->text, ev->data.scalar.value, sl);
  n->text[sl] = '\0';
  n->len = sl;
  n->quoted = st != YAML_PLAIN_SCALAR_STYLE;
  return attach(b->t, b->stack, b->depth, n) ? -1 : 0;
}

/* The tag of a node event, or NULL (none, or not a node). */
static const yaml_char_t *event_tag(const yaml_event_t *ev)
{
  switch (ev->type) {
  case YAML_SCALAR_EVENT:
    return ev->data.scalar.tag;
  case YAML_SEQUENCE_START_EVENT:
    return ev->data.sequence_start.tag;
  case YAML_MAPPING_START_EVENT:
    return ev->data.mapping_start.tag;
  default:
    return NULL;
  }
}

/* A mapping or sequence start into the tree.  0; 1 after a diagnostic; -1
 * out of memory. */
static int add_container(builder *b, const yaml_event_t *ev, int line, int col, iso_diag *diag)
{
  if (b->depth >= ISO_PROBLEM_MAX_DEPTH) {
    set_diag(diag, line, col, "nesting deeper than %d levels", ISO_PROBLEM_MAX_DEPTH);
    return 1;
  }
  ynode *n = new_node(b->t, ev->type == YAML_MAPPING_START_EVENT ? YN_MAP : YN_SEQ, line, col);
  if (!n || attach(b->t, b->stack, b->depth, n))
    return -1;
  b->stack[b->depth].node = n;
  b->stack[b->depth].key = NULL;
  b->depth++;
  return 0;
}

/* One parser event into the tree.  0; 1 after a diagnostic (the input is
 * refused); -1 out of memory. */
static int add_event(builder *b, const yaml_event_t *ev, iso_diag *diag)
{
  int line, col;
  event_position(ev, b->stack, b->depth, &line, &col);
  if (event_tag(ev)) { /* the node's start mark: its tag, or an anchor before it */
    set_diag(diag, line, col, "YAML tags (such as !!str) are not supported in problem files");
    return 1;
  }
  int rc = 0;
  switch (ev->type) {
  case YAML_DOCUMENT_START_EVENT:
    if (++b->docs > 1) {
      set_diag(diag, line, col, "more than one YAML document in the file");
      rc = 1;
    }
    break;
  case YAML_ALIAS_EVENT:
    set_diag(diag, line, col, "YAML aliases are not supported in problem files");
    rc = 1;
    break;
  case YAML_SCALAR_EVENT:
    rc = add_scalar(b, ev, line, col, diag);
    break;
  case YAML_SEQUENCE_START_EVENT:
  case YAML_MAPPING_START_EVENT:
    rc = add_container(b, ev, line, col, diag);
    break;
  case YAML_SEQUENCE_END_EVENT:
  case YAML_MAPPING_END_EVENT:
    b->depth--;
    break;
  default:
    break;
  }
  if (rc == 0 && b->t->n_nodes > ISO_PROBLEM_MAX_NODES) {
    set_diag(diag, line, col, "more than %zu YAML nodes", (size_t)ISO_PROBLEM_MAX_NODES);
    rc = 1;
  }
  return rc;
}

/* After yaml_parser_parse failed: the diagnostic.  1 after it; -1 out of
 * memory.  chars is the text's length in characters (prescan): an error
 * there is the end of the text arriving inside something still open. */
static int stream_error(const builder *b, const yaml_parser_t *p, const char *text, size_t len,
                        size_t chars, iso_diag *diag)
{
  const char *problem = p->problem ? p->problem : "syntax error";
  int line, col;
  if (p->error == YAML_MEMORY_ERROR)
    return -1;
  if (p->error == YAML_READER_ERROR) { /* no mark, a byte offset */
    offset_position(text, len, p->problem_offset, &line, &col);
    if (p->problem_value >= 0)
      set_diag(diag, line, col, "invalid YAML: %s (U+%04X)", problem, (unsigned)p->problem_value);
    else
      set_diag(diag, line, col, "invalid YAML: %s", problem);
    return 1;
  }
  int at_end = p->problem_mark.index >= chars;
  const char *ctx = p->context;
  int cl = one_based(p->context_mark.line), cc = one_based(p->context_mark.column);
  if (at_end && p->error == YAML_PARSER_ERROR && b->depth > 0) {
    const ynode *open = b->stack[b->depth - 1].node;
    set_diag(diag, open->line, open->col,
             "invalid YAML: the file ends inside this %s (truncated?)",
             open->kind == YN_MAP ? "mapping" : "sequence");
  } else if (at_end && ctx && strncmp(ctx, "while scanning a", 16) == 0) {
    /* "while scanning a quoted scalar", "... an anchor": what was left open */
    const char *what = ctx + 16;
    if (*what == 'n')
      what++;
    while (*what == ' ')
      what++;
    set_diag(diag, cl, cc, "invalid YAML: the file ends inside this %s (truncated?)", what);
  } else if (ctx) {
    set_diag(diag, one_based(p->problem_mark.line), one_based(p->problem_mark.column),
             "invalid YAML: %s (%s started at line %d, column %d)", problem, ctx, cl, cc);
  } else {
    set_diag(diag, one_based(p->problem_mark.line), one_based(p->problem_mark.column),
             "invalid YAML: %s", problem);
  }
  return 1;
}

/* Events from text into b until the stream ends or a refusal.  0; 1 after
 * a diagnostic; -1 out of memory. */
static int build(builder *b, yaml_parser_t *p, const char *text, size_t len, size_t chars,
                 iso_diag *diag)
{
  yaml_parser_set_input_string(p, (const unsigned char *)text, len);
  for (;;) {
    yaml_event_t ev;
    if (!yaml_parser_parse(p, &ev))
      return stream_error(b, p, text, len, chars, diag);
    int end = ev.type == YAML_STREAM_END_EVENT;
    int rc = add_event(b, &ev, diag);
    yaml_event_delete(&ev);
    if (rc || end)
      return rc;
  }
}

iso_status iso__ytree_parse(const char *text, size_t len, ytree **out, iso_diag *diag)
{
  *out = NULL;
  size_t chars = 0;
  if (prescan(text, len, &chars, diag))
    return ISO_EPARSE;
  builder b = {.t = calloc(1, sizeof *b.t)};
  yaml_parser_t p;
  int rc = -1;
  if (b.t && yaml_parser_initialize(&p)) {
    rc = build(&b, &p, text, len, chars, diag);
    yaml_parser_delete(&p);
  }
  if (rc == 0 && !b.t->root) {
    set_diag(diag, 1, 1, "the file is empty (no YAML document)");
    rc = 1;
  }
  if (rc == 0) {
    *out = b.t;
    return ISO_OK;
  }
  iso__ytree_free(b.t);
  if (rc > 0)
    return ISO_EPARSE;
  set_diag(diag, 1, 1, "out of memory while reading the file");
  return ISO_ENOMEM;
}
