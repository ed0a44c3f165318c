/* sh_help_topic.c: the commands by topic, for `help` (the list grouped),
 * `help TOPIC` (one group) and `apropos WORD` (the commands whose name,
 * synopsis, help or keys mention WORD). A command in no topic's list is
 * the language's (the interpreter's built-ins); tests/sh/keys.sh checks
 * that every bladesh command has a topic, so the lists cannot go stale. */
#include "sh_help.h"
#include "sh_text.h"

#include <ctype.h>
#include <string.h>
#include <strings.h>

static const char *const t_model[] = { "reference", "material", "section", "shroud", "blade", "lumped", "row",
				       "ring", "friction", "friction-element", "ground", "damping", "speed", NULL };
static const char *const t_excite[] = { "excite", NULL };
static const char *const t_analysis[] = { "run", "modes", "campbell", "sensitivity", NULL };
static const char *const t_steady[] = { "hbm", "frc", NULL };
static const char *const t_results[] = { "runs", "stat", "stats", "table", "plot", "signals", "show", "reset", NULL };
static const char *const t_data[] = { "record", "records", "compare", "calibrate", NULL };
static const char *const t_ident[] = { "diagnose", "extension", "extensions", "extend", NULL };
static const char *const t_shell[] = { "help", "apropos", "exit", "quit", "version", "write", "source",
				       "precision", NULL };

const sh_topic sh_topics[] = {
	{ "model", "The model: blades, rows, rings, friction, damping, speed", t_model },
	{ "excitation", "Excitation", t_excite },
	{ "analysis", "Time integration and modes", t_analysis },
	{ "steady", "Periodic steady state", t_steady },
	{ "results", "Results: tables, statistics, plots", t_results },
	{ "data", "Measured data", t_data },
	{ "identification", "What the model misses: diagnose and extensions", t_ident },
	{ "shell", "The shell", t_shell },
	{ NULL, NULL, NULL }
};

const sh_topic *sh_topic_find(const char *name)
{
	for (const sh_topic *t = sh_topics; t->name; t++)
		if (strcmp(t->name, name) == 0)
			return t;
	return NULL;
}

const sh_topic *sh_topic_of(const char *cmd)
{
	for (const sh_topic *t = sh_topics; t->name; t++)
		for (const char *const *c = t->cmds; *c; c++)
			if (strcmp(*c, cmd) == 0)
				return t;
	return NULL;
}

/* case-insensitive: does s mention w */
static int mentions(const char *s, const char *w)
{
	size_t n = strlen(w);
	for (; s && *s; s++)
		if (strncasecmp(s, w, n) == 0)
			return 1;
	return 0;
}

int sh_mentions(const lfi_cmddef *def, const char *word)
{
	if (mentions(def->name, word) || mentions(def->synopsis, word) || mentions(def->help, word))
		return 1;
	for (const lfi_keyspec *k = def->keys; k && k->name; k++)
		if (mentions(k->name, word) || mentions(k->doc, word) || mentions(k->choices, word))
			return 1;
	return 0;
}
