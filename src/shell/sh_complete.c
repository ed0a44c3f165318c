/* sh_complete.c: what to complete, from the text before the cursor. */
#include "sh_complete.h"

#include <stdlib.h>
#include <string.h>

typedef struct cands {
	char **v;
	size_t n, cap;
	int failed;
} cands;

static void push(cands *c, const char *s, size_t n, const char *suffix)
{
	if (c->failed)
		return;
	if (c->n + 2 > c->cap) {
		size_t cap = c->cap ? 2 * c->cap : 16;
		char **v = realloc(c->v, cap * sizeof *v);
		if (!v) {
			c->failed = 1;
			return;
		}
		c->v = v;
		c->cap = cap;
	}
	size_t m = strlen(suffix);
	char *copy = malloc(n + m + 1);
	if (!copy) {
		c->failed = 1;
		return;
	}
	memcpy(copy, s, n);
	memcpy(copy + n, suffix, m + 1);
	c->v[c->n++] = copy;
	c->v[c->n] = NULL;
}

typedef struct name_ctx {
	cands *c;
	const char *prefix;
} name_ctx;

static void add_name(const lfi_cmddef *def, void *ctx)
{
	name_ctx *nc = ctx;
	if (strncmp(def->name, nc->prefix, strlen(nc->prefix)) == 0)
		push(nc->c, def->name, strlen(def->name), "");
}

/* Start of the command that the cursor is in: after the last separator. */
static const char *command_start(const char *before, const char *end)
{
	const char *p = end;
	while (p > before && (!strchr(";\n[{", p[-1]) || (p[-1] == '{' && p - 1 > before && p[-2] == '=')))
		p--;   /* a {list} after key= is a value, not a body */
	return p;
}

/* Copies the first word of [p, end) into a malloc'd string ("" if none). */
static char *first_word(const char *p, const char *end, const char **after)
{
	while (p < end && (*p == ' ' || *p == '\t'))
		p++;
	const char *q = p;
	while (q < end && *q != ' ' && *q != '\t')
		q++;
	*after = q;
	char *w = malloc((size_t)(q - p) + 1);
	if (w) {
		memcpy(w, p, (size_t)(q - p));
		w[q - p] = '\0';
	}
	return w;
}

/* Whether "key=" already occurs as a word in [p, end). */
static int key_given(const char *key, const char *p, const char *end)
{
	size_t n = strlen(key);
	for (; p + n < end; p++)
		if ((p[-1] == ' ' || p[-1] == '\t') && strncmp(p, key, n) == 0 && p[n] == '=')
			return 1;
	return 0;
}

static sh_complete_value_fn value_fn;
static void *value_ctx;

void sh_complete_set_values(sh_complete_value_fn fn, void *ctx)
{
	value_fn = fn;
	value_ctx = ctx;
}

/* The key whose value the cursor is in: "key=" just before it, or
 * "key={a b " (an open list); its name into key ("" if none). */
static void value_key(const char *start, const char *end, char *key, size_t n)
{
	const char *p = end;
	key[0] = '\0';
	if (p > start && p[-1] != '=') {   /* inside an open list? */
		while (p > start && p[-1] != '{' && p[-1] != '}' && p[-1] != '=')
			p--;
		if (p - 1 <= start || p[-1] != '{' || p[-2] != '=')
			return;
		p--;
	}
	const char *q = p - 1;   /* at '=' */
	const char *k = q;
	while (k > start && k[-1] != ' ' && k[-1] != '\t')
		k--;
	if (q > k && (size_t)(q - k) < n) {
		memcpy(key, k, (size_t)(q - k));
		key[q - k] = '\0';
	}
}

static void add_value(void *ctx, const char *s)
{
	name_ctx *nc = ctx;
	if (strncmp(s, nc->prefix, strlen(nc->prefix)) == 0)
		push(nc->c, s, strlen(s), "");
}

/* The words of a '|' list (an enum's choices) that start with prefix. */
static void add_choices(name_ctx *nc, const char *list)
{
	while (list && *list) {
		size_t n = strcspn(list, "|");
		char w[64];
		if (n < sizeof w) {
			memcpy(w, list, n);
			w[n] = '\0';
			add_value(nc, w);
		}
		list += n + (list[n] == '|');
	}
}

/* The first positional word's alternatives in the synopsis: "stat
 * peak|max|..." and "excite harmonic ... | excite pulses ..." give the
 * lower-case words after the command name. */
static void add_subcommands(name_ctx *nc, const lfi_cmddef *def)
{
	size_t n = strlen(def->name);
	for (const char *s = def->synopsis; s && (s = strstr(s, def->name)); s += n) {
		if ((s != def->synopsis && s[-1] != ' ') || s[n] != ' ')
			continue;
		const char *w = s + n + 1;
		size_t len = strspn(w, "abcdefghijklmnopqrstuvwxyz-|");
		if (len == 0 || (w[len] != ' ' && w[len] != '\0'))
			continue;
		char buf[160];
		if (len < sizeof buf) {
			memcpy(buf, w, len);
			buf[len] = '\0';
			add_choices(nc, buf);
		}
	}
}

/* The values of key of command def: its enum's choices, yes/no, or the
 * host's (signal, run and record names). */
static void add_key_values(lfi_interp *in, name_ctx *nc, const lfi_cmddef *def, const char *key)
{
	for (const lfi_keyspec *k = def->keys; k && k->name; k++) {
		if (strcmp(k->name, key) != 0)
			continue;
		if (k->type == LFI_KEY_ENUM)
			add_choices(nc, k->choices);
		else if (k->type == LFI_KEY_BOOL)
			add_choices(nc, "yes|no");
		else if (value_fn)
			value_fn(in, def->name, key, add_value, nc, value_ctx);
		return;
	}
}

/* Does [p, end) hold a word already (a positional or key=value)? */
static int has_word(const char *p, const char *end)
{
	while (p < end && (*p == ' ' || *p == '\t'))
		p++;
	return p < end;
}

char **sh_complete_candidates(lfi_interp *in, const char *before, const char *word,
			      sh_complete_kind *kind)
{
	cands c = { malloc(16 * sizeof(char *)), 0, 16, 0 };
	if (!c.v)
		return NULL;
	c.v[0] = NULL;
	size_t blen = strlen(before), wlen = strlen(word);
	const char *end = before + blen - (wlen < blen ? wlen : blen);
	const char *start = command_start(before, end), *after;
	char *cmd = first_word(start, end, &after);
	if (!cmd) {
		free(c.v);
		return NULL;
	}
	*kind = *cmd ? SH_COMPLETE_ARG : SH_COMPLETE_COMMAND;
	if (*cmd == '\0') {
		name_ctx nc = { &c, word };
		lfi_foreach_command(in, add_name, &nc);
	} else {
		const lfi_cmddef *def = lfi_lookup(in, cmd);
		char key[64];
		name_ctx nc = { &c, word };
		value_key(start, end, key, sizeof key);
		if (def && key[0]) {
			add_key_values(in, &nc, def, key);
			*kind = SH_COMPLETE_VALUE;
		} else if (def && !has_word(after, end) && strcmp(def->name, "help") == 0) {
			lfi_foreach_command(in, add_name, &nc);   /* help COMMAND */
			*kind = SH_COMPLETE_VALUE;
		} else if (def) {
			if (!has_word(after, end))
				add_subcommands(&nc, def);
			for (const lfi_keyspec *k = def->keys; k && k->name; k++)
				if (strncmp(k->name, word, strlen(word)) == 0 && !key_given(k->name, after, end))
					push(&c, k->name, strlen(k->name), "=");
		}
	}
	free(cmd);
	if (c.failed) {
		sh_complete_free(c.v);
		return NULL;
	}
	return c.v;
}

void sh_complete_free(char **v)
{
	for (size_t i = 0; v && v[i]; i++)
		free(v[i]);
	free(v);
}
