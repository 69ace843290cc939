/*
 * yaml.c - build a position-carrying tree from libfyaml's parse events
 * (see yaml_int.h).  Nodes and scalar text live in one arena freed at once.
 */
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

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
static int count_lines(const char *text, size_t len)
{
  int n = 1;
  for (size_t i = 0; i < len; i++)
    if (text[i] == '\n' && i + 1 < len)
      n++;
  return n;
}

/* Swallows libfyaml's own printing; errors are collected instead. */
static void diag_silent(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
  (void)diag;
  (void)user;
  (void)buf;
  (void)len;
}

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

/* Where an event starts, 1-based.  libfyaml marks a quoted scalar or an
 * alias after its opening quote or '*'; an empty scalar has no mark, and
 * then the position is that of the key it is the value of, or of its
 * sequence. */
static void event_position(struct fy_event *ev, const frame *stack, int depth, int *line,
                           int *col)
{
  const struct fy_mark *mk = fy_event_start_mark(ev);
  if (!mk) {
    const frame *f = depth > 0 ? &stack[depth - 1] : NULL;
    const ynode *at = f ? (f->key ? f->key : f->node) : NULL;
    *line = at ? at->line : 1;
    *col = at ? at->col : 1;
    return;
  }
  *line = mk->line + 1;
  *col = mk->column + 1;
  int back = ev->type == FYET_ALIAS;
  if (ev->type == FYET_SCALAR) {
    enum fy_scalar_style st = fy_token_scalar_style(ev->scalar.value);
    back = st == FYSS_SINGLE_QUOTED || st == FYSS_DOUBLE_QUOTED;
  }
  if (back && *col > 1)
    --*col;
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

/* Checks made before libfyaml sees the text, each against a weakness of
 * libfyaml 0.7.12: invalid UTF-8 (some sequences make its scanner loop
 * forever), and flow brackets nested past the depth limit (it tokenizes a
 * whole run of '[' before the first event, about 340 bytes of memory per
 * bracket), and block explicit keys ("? key"), inside which a simple key
 * whose ':' is followed by a tab and a '-' makes it free a simple key twice
 * (fy_fetch_value; "? 1:\t-" is enough, found by tests/fuzz).  Problem files
 * have no use for explicit keys: a key is a plain name.  The bracket count
 * skips comments and quoted scalars; it can only undercount what libfyaml
 * would nest.  An explicit key is a '?' followed by a blank that leads its
 * line (after indentation and "- " entries) outside flow brackets. */
static int prescan(const char *text, size_t len, iso_diag *diag)
{
  const unsigned char *p = (const unsigned char *)text;
  int line = 1, col = 1, depth = 0;
  char quote = 0;
  int comment = 0;
  int lead = 1; /* only blanks and "- " so far on this line */
  unsigned char prev = '\n';
  for (size_t i = 0; i < len;) {
    size_t n = utf8_length(p + i, len - i);
    if (!n) {
      set_diag(diag, line, col, "the file is not valid UTF-8 text (byte 0x%02x)", p[i]);
      return -1;
    }
    unsigned char ch = p[i];
    if (ch == '\n') {
      line++;
      col = 1;
      comment = 0;
    } else {
      col++;
    }
    if (n == 1 && !comment && !quote && lead && ch != ' ' && ch != '\t' && ch != '\n') {
      int blank_next = i + 1 >= len || strchr(" \t\r\n", p[i + 1]);
      if (ch == '?' && blank_next && depth == 0) {
        set_diag(diag, line, col - 1, "explicit keys ('? key') are not supported in problem files");
        return -1;
      }
      if (!(ch == '-' && blank_next))
        lead = 0;
    }
    if (ch == '\n')
      lead = 1;
    if (n == 1 && !comment) {
      if (quote) {
        if (quote == '"' && ch == '\\' && i + 1 < len) {
          i += 2;
          col++;
          prev = 'a';
          continue;
        }
        if (ch == (unsigned char)quote)
          quote = 0;
      } else if (ch == '#' && (prev == ' ' || prev == '\t' || prev == '\n')) {
        comment = 1;
      } else if ((ch == '\'' || ch == '"') &&
                 strchr(" \t\n[{,:-", prev ? prev : ' ')) {
        quote = (char)ch;
      } else if (ch == '[' || ch == '{') {
        if (++depth > ISO_PROBLEM_MAX_DEPTH) {
          set_diag(diag, line, col - 1, "nesting deeper than %d levels", ISO_PROBLEM_MAX_DEPTH);
          return -1;
        }
      } else if ((ch == ']' || ch == '}') && depth > 0) {
        depth--;
      }
    }
    prev = ch;
    i += n;
  }
  return 0;
}

/* The event parser over text, quiet, its errors collected in *fyd.  0, or
 * -1 out of memory (whatever was made is in *fyd and *fyp). */
static int parser_open(const char *text, size_t len, struct fy_diag **fyd,
                       struct fy_parser **fyp)
{
  struct fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.output_fn = diag_silent;
  dcfg.fp = NULL;
  if (!(*fyd = fy_diag_create(&dcfg)))
    return -1;
  fy_diag_set_collect_errors(*fyd, true);
  struct fy_parse_cfg cfg = {.search_path = "",
                             .flags = FYPCF_QUIET | FYPCF_DEFAULT_VERSION_1_2 |
                                      FYPCF_DISABLE_RECYCLING,
                             .userdata = NULL,
                             .diag = *fyd};
  *fyp = fy_parser_create(&cfg);
  return *fyp && fy_parser_set_string(*fyp, text, len) == 0 ? 0 : -1;
}

/* The tree being built: its open mappings and sequences. */
typedef struct builder {
  ytree *t;
  frame stack[ISO_PROBLEM_MAX_DEPTH + 1];
  int depth, docs;
} builder;

/* A scalar event into the tree.  0; 1 after a diagnostic; -1 out of memory. */
static int add_scalar(builder *b, struct fy_event *ev, int line, int col, iso_diag *diag)
{
  ynode *n = new_node(b->t, YN_SCALAR, line, col);
  /* Block scalars cost libfyaml 0.7.12 quadratic time to format (many
   * blank lines in one): problem files have no use for them. */
  enum fy_scalar_style st = fy_token_scalar_style(ev->scalar.value);
  if (st == FYSS_LITERAL || st == FYSS_FOLDED) {
    set_diag(diag, line, col, "block scalars (| and >) are not supported in problem files");
    return 1;
  }
  size_t sl = 0;
  const char *s = fy_token_get_text(ev->scalar.value, &sl);
  /* NULL text for a token: libfyaml could not allocate it. */
  if (!n || (!s && ev->scalar.value) || !(n->text = arena_alloc(b->t, sl + 1)))
    return -1;
  if (sl)
    memcpy(n->text, s, sl);
  n->text[sl] = '\0';
  n->len = sl;
  n->quoted = st != FYSS_PLAIN && st != FYSS_ANY;
  return attach(b->t, b->stack, b->depth, n) ? -1 : 0;
}

/* One parser event into the tree.  0; 1 after a diagnostic (the input is
 * refused); -1 out of memory. */
static int add_event(builder *b, struct fy_event *ev, iso_diag *diag)
{
  int line, col;
  event_position(ev, b->stack, b->depth, &line, &col);
  struct fy_token *tag = ev->type == FYET_SCALAR           ? ev->scalar.tag
                         : ev->type == FYET_MAPPING_START  ? ev->mapping_start.tag
                         : ev->type == FYET_SEQUENCE_START ? ev->sequence_start.tag
                                                           : NULL;
  if (tag) {
    const struct fy_mark *tm = fy_token_start_mark(tag);
    if (tm) {
      line = tm->line + 1;
      col = tm->column + 1;
    }
    set_diag(diag, line, col, "YAML tags (such as !!str) are not supported in problem files");
    return 1;
  }
  int rc = 0;
  ynode *n;
  switch (ev->type) {
  case FYET_DOCUMENT_START:
    if (++b->docs > 1) {
      set_diag(diag, line, col, "more than one YAML document in the file");
      rc = 1;
    }
    break;
  case FYET_ALIAS:
    set_diag(diag, line, col, "YAML aliases are not supported in problem files");
    rc = 1;
    break;
  case FYET_SCALAR:
    rc = add_scalar(b, ev, line, col, diag);
    break;
  case FYET_SEQUENCE_START:
  case FYET_MAPPING_START:
    if (b->depth >= ISO_PROBLEM_MAX_DEPTH) {
      set_diag(diag, line, col, "nesting deeper than %d levels", ISO_PROBLEM_MAX_DEPTH);
      rc = 1;
      break;
    }
    n = new_node(b->t, ev->type == FYET_MAPPING_START ? YN_MAP : YN_SEQ, line, col);
    if (!n || attach(b->t, b->stack, b->depth, n))
      return -1;
    b->stack[b->depth].node = n;
    b->stack[b->depth].key = NULL;
    b->depth++;
    break;
  case FYET_SEQUENCE_END:
  case FYET_MAPPING_END:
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

/* After a stream error: its position and message.  1 after the
 * diagnostic; -1 when libfyaml gave none (its memory ran out: it reports
 * every syntax error). */
static int stream_error(const builder *b, struct fy_diag *fyd, const char *text, size_t len,
                        iso_diag *diag)
{
  void *it = NULL;
  struct fy_diag_error *e = fy_diag_errors_iterate(fyd, &it);
  if (!e)
    return -1;
  int line = e->line, col = e->column;
  if (line > count_lines(text, len) && b->depth > 0) {
    /* past the end: the input stops inside an open mapping or sequence */
    const ynode *open = b->stack[b->depth - 1].node;
    set_diag(diag, open->line, open->col,
             "invalid YAML: the file ends inside this %s (truncated?)",
             open->kind == YN_MAP ? "mapping" : "sequence");
  } else {
    set_diag(diag, line > 0 ? line : 1, col > 0 ? col : 1, "invalid YAML: %s", e->msg);
  }
  return 1;
}

iso_status iso__ytree_parse(const char *text, size_t len, ytree **out, iso_diag *diag)
{
  *out = NULL;
  if (prescan(text, len, diag))
    return ISO_EPARSE;
  builder b = {.t = calloc(1, sizeof *b.t)};
  struct fy_diag *fyd = NULL;
  struct fy_parser *fyp = NULL;
  int rc = !b.t || parser_open(text, len, &fyd, &fyp) ? -1 : 0;
  struct fy_event *ev;
  while (rc == 0 && (ev = fy_parser_parse(fyp)) != NULL) {
    rc = add_event(&b, ev, diag);
    fy_parser_event_free(fyp, ev);
  }
  if (rc == 0 && fy_parser_get_stream_error(fyp))
    rc = stream_error(&b, fyd, text, len, diag);
  if (rc == 0 && !b.t->root) {
    set_diag(diag, 1, 1, "the file is empty (no YAML document)");
    rc = 1;
  }
  fy_parser_destroy(fyp);
  fy_diag_destroy(fyd);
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
