/* sh_complete_rl.c: tab completion wired into libedit's readline. */
#include "sh_complete.h"

#include <editline/readline.h>
#include <stdlib.h>
#include <string.h>

/* libedit's callbacks take no context, hence these. */
static lfi_interp *cur_in;
static const sh_buf *cur_pending;
static char **cur_cands;
static size_t cur_next;

static char *generate(const char *text, int state)
{
	(void)text;
	if (state == 0)
		cur_next = 0;
	if (!cur_cands || !cur_cands[cur_next])
		return NULL;
	return strdup(cur_cands[cur_next++]);
}

/* The text before the cursor, with the pending lines in front. */
static char *text_before(int end)
{
	size_t plen = cur_pending ? cur_pending->len : 0;
	size_t n = (size_t)end;
	char *s = malloc(plen + n + 1);
	if (!s)
		return NULL;
	if (plen)
		memcpy(s, cur_pending->data, plen);
	memcpy(s + plen, rl_line_buffer, n);
	s[plen + n] = '\0';
	return s;
}

static char **attempt(const char *text, int start, int end)
{
	(void)start;
	char *before = text_before(end);
	sh_complete_kind kind = SH_COMPLETE_COMMAND;
	sh_complete_free(cur_cands);
	cur_cands = before ? sh_complete_candidates(cur_in, before, text, &kind) : NULL;
	free(before);
	if (cur_cands && cur_cands[0]) {
		/* a key ends in '=' and wants its value right after it */
		rl_completion_append_character = kind == SH_COMPLETE_ARG && strchr(cur_cands[0], '=') ? '\0' : ' ';
		rl_attempted_completion_over = 1;
		return rl_completion_matches(text, generate);
	}
	/* no key matches an argument: let libedit complete a file name; a
	 * command word that matches nothing completes to nothing */
	rl_completion_append_character = ' ';
	rl_attempted_completion_over = kind == SH_COMPLETE_COMMAND;
	return NULL;
}

void sh_complete_init(lfi_interp *in, const sh_buf *pending)
{
	static char breaks[] = " \t\n;[]{}\"=";
	cur_in = in;
	cur_pending = pending;
	rl_attempted_completion_function = attempt;
	rl_basic_word_break_characters = breaks;
	rl_completer_word_break_characters = breaks;
}
