/* sh_help.h: the text forms of help (listing and one command). */
#ifndef SH_HELP_H
#define SH_HELP_H

#include "lfi.h"
#include "sh_buf.h"

/* Column width of help text. */
#define SH_HELP_WIDTH 76
/* Indentation of the continuation lines of a long synopsis. */
#define SH_SYNOPSIS_INDENT 4

/* The part of def's synopsis after the command name ("" if none). */
const char *sh_synopsis_args(const lfi_cmddef *def);

/* Indentation of the command names in a list. */
#define SH_LIST_INDENT 2

/* A topic of help: its name (help NAME), title and commands (sh_help_topic.c). */
typedef struct sh_topic {
	const char *name, *title;
	const char *const *cmds;
} sh_topic;
extern const sh_topic sh_topics[];   /* ends with a NULL name */
const sh_topic *sh_topic_find(const char *name);
const sh_topic *sh_topic_of(const char *cmd);   /* NULL: the language's */
/* Does def's name, synopsis, help or a key mention word (any case)? */
int sh_mentions(const lfi_cmddef *def, const char *word);

/* Appends the list of all commands by topic: a title line "Title (help
 * NAME):", then the commands, names indented by SH_LIST_INDENT and aligned,
 * one per line; the built-ins last under "language". */
int sh_help_list(lfi_interp *in, sh_buf *b);
/* The same for one topic (name: a topic, or "language"). */
int sh_help_topic(lfi_interp *in, const char *name, sh_buf *b);
/* The commands that mention word, listed the same way; returns their count,
 * or -1 out of memory. */
int sh_help_apropos(lfi_interp *in, const char *word, sh_buf *b);
/* Appends the synopsis, the help text and the keys of one command. */
int sh_help_command(const lfi_cmddef *def, sh_buf *b);
/* Appends "Keys:" and a line per key of def (NAME=VALUE, its doc from the
 * column), lines of at most width columns; nothing if def has no keys. */
int sh_help_keys(const lfi_cmddef *def, sh_buf *b, int width);

/* Appends "; did you mean 'a' or 'b'?" when some command names are close to
 * name; nothing otherwise. */
int sh_suggest(lfi_interp *in, const char *name, sh_buf *b);

/* Writes b to stdout; returns 0, or -1 with errno set. */
int sh_write_stdout(const sh_buf *b);

#endif
