/* lfi_eval.c: the evaluator. It walks a script command by command: the
 * parser finds each word, the evaluator substitutes variables, [commands]
 * and backslashes, then calls the command. Each evaluation of a text is a
 * level; a level knows where its text lives in the source (the site) and
 * where the words of its current command are, so that errors and the
 * bodies of if/while/proc keep exact file positions. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The words of the command being built. */
typedef struct lfi_argv {
	char **v;
	int n, cap;
} lfi_argv;

static void lfi_argv_clear(lfi_argv *a)
{
	for (int i = 0; i < a->n; i++)
		free(a->v[i]);
	a->n = 0;
}

/* An error at offset i of text evaluated at site: placed exactly when the
 * text is part of the current level's source, else at the command. */
static void lfi_error_in_site(lfi_interp *in, lfi_site site, size_t i, const char *msg)
{
	lfi_level *L = in->level;
	if (L && site.src && site.src == L->site.src && site.base + i >= L->site.base)
		lfi_error_at_off(in, site.base + i - L->site.base, "%s", msg);
	else
		lfi_error(in, "%s", msg);
}

/* Appends the value of variable name to out. */
static lfi_status lfi_subst_var(lfi_interp *in, const char *name, size_t n, lfi_site site, size_t at, lfi_buf *out)
{
	char *nm = lfi_strndup(name, n);
	if (!nm) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	lfi_var *v = lfi_var_find(in, in->frame, nm, 0);
	if (!v) {
		lfi_buf msg;
		lfi_buf_init(&msg);
		lfi_buf_printf(&msg, "can't read '%.100s': no such variable", nm);
		lfi_error_in_site(in, site, at, lfi_buf_str(&msg));
		lfi_buf_free(&msg);
		free(nm);
		return LFI_ERROR;
	}
	free(nm);
	lfi_buf_add(out, lfi_buf_str(&v->val), v->val.len);
	return LFI_OK;
}

/* Evaluates the [command] text[open..close] and appends its result. */
static lfi_status lfi_subst_cmd(lfi_interp *in, const char *text, size_t open, size_t close, lfi_site site, lfi_buf *out)
{
	lfi_site sub = {site.src, site.base + open + 1};
	lfi_status st = lfi_eval_site(in, text + open + 1, close - open - 1, sub, LFI_LV_BODY);
	if (st == LFI_OK)
		lfi_buf_add(out, lfi_result(in), in->result.len);
	return st;
}

lfi_status lfi_subst_site(lfi_interp *in, const char *text, size_t a, size_t b, lfi_site site, lfi_buf *out)
{
	lfi_parser p;
	lfi_parse_init(&p, text, b);
	size_t i = a;
	while (i < b) {
		char c = text[i];
		long r;
		size_t ns, ne;
		lfi_status st = LFI_OK;
		if (c == '\\') {
			int k = lfi_parse_backslash(text, i, b, out);
			if (k < 0) {
				lfi_error_in_site(in, site, i, "escape makes a NUL byte");
				return LFI_ERROR;
			}
			i += (size_t)k;
		} else if (c == '$') {
			if ((r = lfi_parse_varname(&p, i, b, &ns, &ne)) < 0) {
				lfi_error_in_site(in, site, p.err_off, p.err);
				return LFI_ERROR;
			}
			if (r == 0) {
				lfi_buf_addc(out, '$');
				i++;
				continue;
			}
			st = lfi_subst_var(in, text + ns, ne - ns, site, i, out);
			i = (size_t)r;
		} else if (c == '[') {
			if ((r = lfi_parse_bracket(&p, i)) < 0) {
				lfi_error_in_site(in, site, p.err_off, p.err);
				return LFI_ERROR;
			}
			st = lfi_subst_cmd(in, text, i, (size_t)r, site, out);
			i = (size_t)r + 1;
		} else {
			size_t j = i;
			while (j < b && text[j] != '\\' && text[j] != '$' && text[j] != '[')
				j++;
			lfi_buf_add(out, text + i, j - i);
			i = j;
		}
		if (st != LFI_OK)
			return st;
	}
	return out->err ? lfi_buf_fail(in, out) : LFI_OK;
}

/* Records the location of a word in the current command. */
static int lfi_push_word(lfi_level *L, const lfi_word *w, int verbatim)
{
	if (L->nwords == L->capwords) {
		int cap = L->capwords ? L->capwords * 2 : 16;
		lfi_wloc *v = realloc(L->words, (size_t)cap * sizeof *v);
		if (!v)
			return -1;
		L->words = v;
		L->capwords = cap;
	}
	lfi_wloc *l = &L->words[L->nwords++];
	l->off = w->start;
	l->coff = w->cstart;
	l->verbatim = verbatim;
	return 0;
}

static int lfi_push_arg(lfi_argv *a, char *s)
{
	if (a->n + 1 >= a->cap) {
		int cap = a->cap ? a->cap * 2 : 16;
		char **v = cap <= LFI_MAX_LIST ? realloc(a->v, (size_t)cap * sizeof *v) : NULL;
		if (!v)
			return -1;
		a->v = v;
		a->cap = cap;
	}
	a->v[a->n++] = s;
	a->v[a->n] = NULL;
	return 0;
}

/* A syntax error; for a missing close-brace, also where the innermost
 * unclosed brace is (a body's opening brace is far from the mistake). */
static lfi_status lfi_parse_error(lfi_interp *in, lfi_level *L, const lfi_parser *p)
{
	if (p->err_inner == (size_t)-1 || !L->site.src) {
		lfi_error_at_off(in, p->err_off, "%s", p->err);
		return LFI_ERROR;
	}
	lfi_src *s = L->site.src;
	size_t at = L->site.base + p->err_inner, ls = at;
	while (ls > 0 && s->text[ls - 1] != '\n')
		ls--;
	lfi_error_at_off(in, p->err_off, "%s (the innermost unclosed '{' is at line %d, column %zu)", p->err,
			 lfi_src_line(s, at), at - ls + 1);
	return LFI_ERROR;
}

/* {*}word: each element of the word's value becomes a word. */
static lfi_status lfi_expand_word(lfi_interp *in, lfi_level *L, const lfi_word *w, lfi_buf *b, lfi_argv *a)
{
	char **e;
	const char *err;
	int n = lfi_list_split_n(lfi_buf_str(b), b->len, &e, &err);
	if (n < 0) {
		lfi_error_at_off(in, w->start, "%s", err);
		return LFI_ERROR;
	}
	int i;
	for (i = 0; i < n; i++)
		if (lfi_push_word(L, w, 0) || lfi_push_arg(a, e[i]))
			break;
	if (i < n) {
		for (; i < n; i++)
			free(e[i]);
		free(e);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	free(e);
	return LFI_OK;
}

/* Parses and substitutes the words of the command at p->pos. */
static lfi_status lfi_eval_words(lfi_interp *in, lfi_level *L, lfi_parser *p, lfi_argv *a)
{
	L->nwords = 0;
	for (;;) {
		lfi_word w;
		int r = lfi_parse_word(p, &w);
		if (r == 0)
			return LFI_OK;
		if (r < 0)
			return lfi_parse_error(in, L, p);
		lfi_buf b;
		lfi_buf_init(&b);
		lfi_buf_add(&b, "", 0);
		size_t n = w.cend - w.cstart;
		if (w.kind == LFI_W_KEY) /* NAME= then the braced or quoted part */
			lfi_buf_add(&b, p->text + w.start, w.qopen - w.start);
		if (w.kind == LFI_W_BRACE || (w.kind == LFI_W_KEY && p->text[w.qopen] == '{')) {
			lfi_buf_add(&b, p->text + w.cstart, n);
		} else if (lfi_subst_site(in, p->text, w.cstart, w.cend, L->site, &b) != LFI_OK) {
			lfi_buf_free(&b);
			return LFI_ERROR;
		}
		if (b.err) {
			lfi_buf_fail(in, &b);
			lfi_buf_free(&b);
			return LFI_ERROR;
		}
		if (w.expand) {
			lfi_status st = lfi_expand_word(in, L, &w, &b, a);
			lfi_buf_free(&b);
			if (st != LFI_OK)
				return st;
			continue;
		}
		int verbatim = b.len == n && !memcmp(b.s, p->text + w.cstart, n);
		if (lfi_push_word(L, &w, verbatim) || lfi_push_arg(a, b.s)) {
			lfi_buf_free(&b);
			lfi_error(in, "out of memory");
			return LFI_ERROR;
		}
	}
}

/* The error for an unknown command, with the closest name. */
/* A code point that prints as nothing or as a blank: a pasted no-break
 * space, a zero-width space or joiner, a soft hyphen, a byte-order mark. */
static int invisible(unsigned cp)
{
	return cp < 0x20 || cp == 0x7f || cp == 0xa0 || cp == 0xad || (cp >= 0x2000 && cp <= 0x200f) ||
	       cp == 0x2028 || cp == 0x2029 || cp == 0x202f || cp == 0x205f || cp == 0x2060 || cp == 0xfeff;
}

/* name with each invisible character written as <U+XXXX> into out (n
 * bytes); 1 if there was one. */
static int show_invisible(const char *name, char *out, size_t n)
{
	size_t len = strlen(name), o = 0;
	int any = 0;
	for (size_t i = 0; i < len && o + 12 < n;) {
		const unsigned char *s = (const unsigned char *)name + i;
		int k = lfi_utf8_len(name + i, len - i);
		unsigned cp = k == 1 ? s[0] : k == 2 ? (s[0] & 0x1fu) << 6 | (s[1] & 0x3fu)
				 : k == 3 ? (s[0] & 0x0fu) << 12 | (s[1] & 0x3fu) << 6 | (s[2] & 0x3fu)
					  : (s[0] & 0x07u) << 18 | (s[1] & 0x3fu) << 12 | (s[2] & 0x3fu) << 6 | (s[3] & 0x3fu);
		if (invisible(cp)) {
			o += (size_t)snprintf(out + o, n - o, "<U+%04X>", cp);
			any = 1;
		} else {
			memcpy(out + o, name + i, (size_t)k);
			o += (size_t)k;
		}
		i += (size_t)k;
	}
	out[o] = '\0';
	return any;
}

static lfi_status lfi_unknown(lfi_interp *in, const char *name)
{
	char shown[400];
	if (show_invisible(name, shown, sizeof shown)) {
		lfi_error(in, "unknown command '%.300s': it holds an invisible character (shown as <U+XXXX>), "
			  "pasted perhaps; retype it", shown);
		return LFI_ERROR;
	}
	size_t n;
	lfi_entry **v = lfi_map_sorted(&in->cmds, &n);
	const char **names = malloc((n + 1) * sizeof *names);
	const char *close = NULL;
	if (v && names) {
		for (size_t i = 0; i < n; i++)
			names[i] = v[i]->key;
		close = lfi_closest(name, names, n);
	}
	if (close)
		lfi_error(in, "unknown command '%.100s'; did you mean '%s'?", name, close);
	else
		lfi_error(in, "unknown command '%.100s'", name);
	free(names);
	free(v);
	return LFI_ERROR;
}

static lfi_status lfi_invoke(lfi_interp *in, int argc, char **argv)
{
	lfi_cmd *c = lfi_map_get(&in->cmds, argv[0]);
	if (!c)
		return lfi_unknown(in, argv[0]);
	lfi_buf_clear(&in->result);
	lfi_status st = c->def.fn(in, argc, argv, c->def.client);
	if (st == LFI_OK && in->result.err)
		st = lfi_buf_fail(in, &in->result);
	return st;
}

/* Runs the commands of a level's text. */
static lfi_status lfi_eval_level(lfi_interp *in, lfi_level *L, const char *text, size_t len)
{
	lfi_parser p;
	lfi_argv a = {NULL, 0, 0};
	lfi_status st = LFI_OK;
	lfi_parse_init(&p, text, len);
	lfi_buf_clear(&in->result);
	while (st == LFI_OK && lfi_parse_command(&p)) {
		L->cmd_off = p.pos;
		L->nwords = 0;
		if (in->interrupt) {
			lfi_error(in, "interrupted");
			st = LFI_ERROR;
			break;
		}
		st = lfi_eval_words(in, L, &p, &a);
		if (st == LFI_OK && a.n)
			st = lfi_invoke(in, a.n, a.v);
		if (st == LFI_OK && (in->err_located || in->err_msg.len))
			lfi_error_reset(in); /* an error the host handled is over */
		lfi_argv_clear(&a);
	}
	if (st == LFI_ERROR)
		lfi_error_locate(in, L);
	free(a.v);
	return st;
}

/* A procedure body or a top-level script ends return, break, continue. */
static lfi_status lfi_level_end(lfi_interp *in, lfi_level *L, lfi_status st)
{
	if (st == LFI_RETURN) {
		if (!L->up)
			in->returned = 1;
		return LFI_OK;
	}
	if (st == LFI_BREAK || st == LFI_CONTINUE) {
		lfi_error(in, "invoked \"%s\" outside of a loop", st == LFI_BREAK ? "break" : "continue");
		lfi_error_locate(in, L);
		return LFI_ERROR;
	}
	return st;
}

lfi_status lfi_eval_site(lfi_interp *in, const char *text, size_t len, lfi_site site, lfi_lvkind kind)
{
	if (in->depth >= LFI_MAX_DEPTH) {
		lfi_error(in, "too many nested evaluations (infinite recursion?)");
		return LFI_ERROR;
	}
	lfi_level L;
	memset(&L, 0, sizeof L);
	L.up = in->level;
	L.site = site;
	L.kind = kind;
	in->level = &L;
	in->depth++;
	lfi_status st = lfi_eval_level(in, &L, text, len);
	if (kind == LFI_LV_PROC)
		st = lfi_level_end(in, &L, st);
	in->level = L.up;
	in->depth--;
	if (st == LFI_ERROR && kind != LFI_LV_BODY)
		lfi_error_called_from(in, L.up);
	free(L.words);
	return st;
}

lfi_site lfi_arg_site(lfi_interp *in, int argi)
{
	lfi_site s = {NULL, 0};
	lfi_level *L = in->level;
	if (L && L->site.src && argi >= 0 && argi < L->nwords && L->words[argi].verbatim) {
		s.src = L->site.src;
		s.base = L->site.base + L->words[argi].coff;
	}
	return s;
}

lfi_status lfi_eval_arg(lfi_interp *in, int argi, const char *text)
{
	return lfi_eval_site(in, text, strlen(text), lfi_arg_site(in, argi), LFI_LV_BODY);
}

/* A NUL or invalid UTF-8 byte makes the whole script an error. */
static lfi_status lfi_check_text(lfi_interp *in, lfi_src *src)
{
	const char *nul = memchr(src->text, 0, src->len);
	size_t bad = lfi_utf8_check(src->text, nul ? (size_t)(nul - src->text) : src->len);
	lfi_level L;
	memset(&L, 0, sizeof L);
	L.site.src = src;
	if (nul && bad == (size_t)(nul - src->text))
		lfi_error_at_off(in, bad, "NUL byte in script");
	else if (bad < src->len)
		lfi_error_at_off(in, bad, "invalid UTF-8 byte 0x%02x", (unsigned char)src->text[bad]);
	else
		return LFI_OK;
	lfi_error_locate(in, &L);
	if (in->level)
		lfi_error_called_from(in, in->level);
	return LFI_ERROR;
}

lfi_status lfi_eval(lfi_interp *in, const char *text, size_t len, const char *file, int line)
{
	int top = in->depth == 0;
	if (top) {
		lfi_error_reset(in);
		in->returned = 0;
	}
	if (len > LFI_MAX_LEN) {
		lfi_error(in, "script too long (limit %zu MiB)", LFI_MAX_LEN >> 20);
		return LFI_ERROR;
	}
	lfi_src *src = lfi_src_new(file, text ? text : "", text ? len : 0, line);
	if (!src) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	lfi_site site = {src, 0};
	lfi_status st = lfi_check_text(in, src);
	if (st == LFI_OK)
		st = lfi_eval_site(in, src->text, src->len, site, top ? LFI_LV_PROC : LFI_LV_CALL);
	lfi_src_unref(src);
	if (top && st == LFI_ERROR && in->interrupt && !strcmp(lfi_error_message(in), "interrupted"))
		in->interrupt = 0; /* delivered */
	return st;
}

int lfi_returned(lfi_interp *in)
{
	return in->returned;
}

lfi_status lfi_source(lfi_interp *in, const char *path)
{
	FILE *f = fopen(path, "rb");
	lfi_buf b;
	char chunk[8192];
	size_t n;
	if (!f) {
		lfi_error(in, "cannot read '%s': %s", path, strerror(errno));
		return LFI_ERROR;
	}
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0)
		if (lfi_buf_add(&b, chunk, n))
			break;
	int bad = ferror(f);
	int e = errno;
	fclose(f);
	if (bad || b.err) {
		if (b.err)
			lfi_buf_fail(in, &b);
		else
			lfi_error(in, "cannot read '%s': %s", path, strerror(e));
		lfi_buf_free(&b);
		return LFI_ERROR;
	}
	lfi_status st = lfi_eval(in, b.s, b.len, path, 1);
	lfi_buf_free(&b);
	return st == LFI_RETURN ? LFI_OK : st;
}
