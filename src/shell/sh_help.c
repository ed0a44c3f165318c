/* sh_help.c: `help` and `help CMD` as text. */
#include "sh_help.h"
#include "sh_text.h"

#include <stdio.h>
#include <string.h>

const char *sh_synopsis_args(const lfi_cmddef *def)
{
	const char *s = def->synopsis ? def->synopsis : "";
	size_t n = strlen(def->name);
	if (strncmp(s, def->name, n) == 0 && (s[n] == ' ' || s[n] == '\0')) {
		s += n;
		while (*s == ' ')
			s++;
	}
	return s;
}

typedef struct list_state {
	sh_buf *b;
	int width;  /* of the name column */
	int failed;
	const sh_topic *topic;  /* list only its commands; NULL with lang: those of no topic */
	int lang;
	const char *word;       /* apropos: only the commands that mention it */
	int count;
} list_state;

/* Is def in the list being made? */
static int wanted(const lfi_cmddef *def, const list_state *st)
{
	if (st->word)   /* apropos: not itself, whose help gives examples */
		return strcmp(def->name, "apropos") != 0 && sh_mentions(def, st->word);
	const sh_topic *t = sh_topic_of(def->name);
	return st->lang ? t == NULL : t == st->topic;
}

static void measure(const lfi_cmddef *def, void *ctx)
{
	list_state *st = ctx;
	int n = (int)strlen(def->name);
	if (n > st->width)
		st->width = n;
}

static int pad(sh_buf *b, int n)
{
	for (int i = 0; i < n; i++)
		if (sh_buf_putc(b, ' ') != 0)
			return -1;
	return 0;
}

/* One line of the list: the name, and the synopsis's arguments in a
 * column, continued under themselves. */
static void list_one(const lfi_cmddef *def, void *ctx)
{
	list_state *st = ctx;
	if (!wanted(def, st))
		return;
	st->count++;
	const char *args = sh_synopsis_args(def);
	int n = (int)strlen(def->name), indent = SH_LIST_INDENT + st->width + 2;
	sh_fill f = { SH_HELP_WIDTH, indent, indent, 0 };
	if (pad(st->b, SH_LIST_INDENT) != 0 || sh_buf_puts(st->b, def->name) != 0 ||
	    (*args ? pad(st->b, indent - SH_LIST_INDENT - n) != 0 || sh_text_fill_at(st->b, args, strlen(args), &f) != 0
		   : sh_buf_putc(st->b, '\n') != 0))
		st->failed = 1;
}

/* One group: its title line, then its commands. */
static void list_group(lfi_interp *in, list_state *st, const char *name, const char *title)
{
	char head[160];
	snprintf(head, sizeof head, "%s%s (help %s):\n", st->b->len ? "\n" : "", title, name);
	if (sh_buf_puts(st->b, head) != 0)
		st->failed = 1;
	lfi_foreach_command(in, list_one, st);
}

int sh_help_list(lfi_interp *in, sh_buf *b)
{
	list_state st = { b, 0, 0, NULL, 0, NULL, 0 };
	lfi_foreach_command(in, measure, &st);
	for (const sh_topic *t = sh_topics; t->name; t++) {
		st.topic = t;
		list_group(in, &st, t->name, t->title);
	}
	st.topic = NULL;
	st.lang = 1;
	list_group(in, &st, "language", "The command language");
	return st.failed ? -1 : 0;
}

int sh_help_topic(lfi_interp *in, const char *name, sh_buf *b)
{
	const sh_topic *t = sh_topic_find(name);
	list_state st = { b, 0, 0, t, t == NULL, NULL, 0 };
	lfi_foreach_command(in, measure, &st);
	list_group(in, &st, name, t ? t->title : "The command language");
	return st.failed ? -1 : 0;
}

int sh_help_apropos(lfi_interp *in, const char *word, sh_buf *b)
{
	list_state st = { b, 0, 0, NULL, 0, word, 0 };
	lfi_foreach_command(in, measure, &st);
	lfi_foreach_command(in, list_one, &st);
	return st.failed ? -1 : st.count;
}


static int literal_line(const char *s, size_t n, void *ctx)
{
	sh_buf *b = ctx;
	while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
		n--;
	if (sh_buf_append(b, s, n) != 0)
		return -1;
	return sh_buf_putc(b, '\n');
}

int sh_help_command(const lfi_cmddef *def, sh_buf *b)
{
	const char *syn = def->synopsis ? def->synopsis : def->name;
	if (sh_text_fill_hanging(b, syn, strlen(syn), SH_HELP_WIDTH, SH_SYNOPSIS_INDENT) != 0)
		return -1;
	const char *pos = def->help;
	sh_para p;
	while (sh_text_next(&pos, &p)) {
		if (sh_buf_putc(b, '\n') != 0)
			return -1;
		int rc = p.literal ? sh_text_lines(p.text, p.len, literal_line, b)
				   : sh_text_fill(b, p.text, p.len, SH_HELP_WIDTH);
		if (rc != 0)
			return -1;
	}
	if (def->keys && def->keys[0].name && sh_buf_putc(b, '\n') != 0)
		return -1;
	return sh_help_keys(def, b, SH_HELP_WIDTH);
}

int sh_write_stdout(const sh_buf *b)
{
	if (b->len && fwrite(b->data, 1, b->len, stdout) != b->len)
		return -1;
	return fflush(stdout) == 0 ? 0 : -1;
}
