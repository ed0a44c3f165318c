/* sh_complete.h: tab completion for the interactive shell.
 *
 * The first word of a command completes to command names; later words
 * complete to the key= names of that command (lfi_cmddef.keys) and its
 * subcommands (the words after its name in the synopsis), a key's value to
 * its choices (enum, yes/no) or the host's values (sh_complete_set_values),
 * and, when nothing matches, to file names. */
#ifndef SH_COMPLETE_H
#define SH_COMPLETE_H

#include "lfi.h"
#include "sh_buf.h"

/* Hooks completion into the line editor. pending holds the lines already
 * typed of an incomplete command; both must outlive the session. */
void sh_complete_init(lfi_interp *in, const sh_buf *pending);

/* What the word at the cursor is. */
typedef enum {
	SH_COMPLETE_COMMAND,   /* the first word: command names */
	SH_COMPLETE_ARG,       /* a later word: key= names of the command, or its subcommands */
	SH_COMPLETE_VALUE      /* a key's value (after key= or in key={...}), or help's command */
} sh_complete_kind;

/* The host's values of a key (signal names for record=, run names for
 * run=, ...): add(actx, value) for each; completion keeps those that start
 * with the word. Enum keys and booleans complete without it. */
typedef void (*sh_complete_value_fn)(lfi_interp *in, const char *cmd, const char *key,
				     void (*add)(void *actx, const char *value), void *actx, void *ctx);
void sh_complete_set_values(sh_complete_value_fn fn, void *ctx);

/* The candidates for completing word (before is the text before the
 * cursor; it ends with word). Returns a malloc'd NULL-terminated array of
 * malloc'd strings (NULL if out of memory) and sets *kind. Exposed for the
 * tests. */
char **sh_complete_candidates(lfi_interp *in, const char *before, const char *word,
			      sh_complete_kind *kind);
void sh_complete_free(char **v);

#endif
