/* sh_commands.c: the registration table of shell-level commands.
 *
 * To add a command, add one entry: name, handler, synopsis, help text and
 * key specs (the array its handler parses, for help and completion).
 * Nothing else needs to change: `help`, completion and the man page pick it
 * up. */
#include "sh_commands.h"
#include "sh_bl.h"
#include "sh_meas.h"
#include "sh_ext.h"
#include "sh_diag.h"
#include "sh_app.h"
#include "sh_hb.h"

#include <stddef.h>

const lfi_cmddef sh_command_table[] = {
	{ "help", sh_cmd_help, NULL, NULL,
	  "help ?COMMAND|TOPIC? ?format=text|mdoc?",
	  "Without COMMAND, lists every command with its synopsis, by topic: model, "
	  "excitation, analysis, steady, results, data, identification, shell, and the "
	  "command language's built-ins (language). help TOPIC lists one of them. With "
	  "COMMAND, prints its synopsis, its description and its keys. An unknown "
	  "COMMAND is an error that suggests the closest command names; apropos WORD "
	  "finds the commands whose help mentions a word.\n\n"
	  "format=mdoc gives the same text as mdoc source, as used to build the "
	  "COMMANDS section of bladesh(7); the default is format=text. The text "
	  "is printed to standard output and the result is empty.",
	  sh_keys_help },
	{ "apropos", sh_cmd_apropos, NULL, NULL,
	  "apropos WORD",
	  "Lists the commands whose name, synopsis, help or keys mention WORD (in any "
	  "case), as help lists them; none is a note on standard error, not an error.\n\n"
	  "  apropos hysteresis\n"
	  "  apropos normal",
	  NULL },
	{ "exit", sh_cmd_exit, NULL, NULL,
	  "exit ?CODE?",
	  "Leaves bladesh at once with exit status CODE, an integer from 0 to 255 "
	  "(default 0). In an interactive session the history is saved first.",
	  NULL },
	{ "quit", sh_cmd_exit, NULL, NULL,
	  "quit ?CODE?",
	  "The same as exit.",
	  NULL },
	{ "version", sh_cmd_version, NULL, NULL,
	  "version",
	  "Returns the version of bladesh, for example 0.1.0.",
	  NULL },
	{ "write", sh_cmd_write, NULL, NULL,
	  "write file=PATH ?append=BOOL? ?newline=BOOL? ?--? ?TEXT ...?",
	  "Writes the TEXT words, separated by single spaces, to the file PATH and "
	  "returns an empty result. Use it to keep data files apart from the "
	  "standard output, for example a gnuplot data file next to the plot "
	  "commands that a script prints.\n\n"
	  "The keys come first: the text starts at the first word without '=', "
	  "or after the word --, so that it may contain '=' signs.\n\n"
	  "append=yes adds to the end of an existing file instead of replacing "
	  "it (default no). newline=no leaves out the newline that otherwise ends "
	  "the text (default yes). The file is created if needed; failing to open "
	  "or write it is an error. A new or replaced file is written under a "
	  "temporary name and renamed when complete, so it is never left half "
	  "written; with append=yes the text is added in a single write.\n\n"
	  "  write file=modes.dat append=yes \"$n $f\"\n"
	  "  write file=plot.gp -- set xrange \\[0:$t\\]",
	  sh_keys_write },
	{ NULL }
};

/* Every table, each registered with the one application state. */
static const lfi_cmddef *const sh_tables[] = {
	sh_bl_commands,
	sh_meas_commands,
	sh_ext_commands,
	sh_diag_commands,
	sh_hb_commands,
	sh_command_table,
	NULL
};

int sh_register_commands(lfi_interp *in)
{
	sh_ext_keys_init();   /* the extension tables' keys, from the catalogue */
	sh_app *app = sh_app_new();
	if (!app)
		return -1;
	int rc = 0;
	for (size_t i = 0; sh_tables[i] && rc == 0; i++)
		rc = sh_app_register(in, app, sh_tables[i]);
	sh_app_complete_init(app);
	sh_app_release(app);   /* the commands hold it now */
	return rc;
}
