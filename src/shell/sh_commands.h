/* sh_commands.h: the table of shell-level commands.
 *
 * Every command the shell adds to the language (help, exit, version, write,
 * and later the domain commands) is one entry of the table in sh_commands.c.
 * The synopsis and help text of an entry are the single source of truth for
 * `help CMD`, for tab completion and for the COMMANDS section of bladesh(7).
 *
 * Help text conventions (see sh_text.h): paragraphs are separated by blank
 * lines and are reflowed; a paragraph whose first line starts with a space or
 * a tab is printed literally (examples).
 */
#ifndef SH_COMMANDS_H
#define SH_COMMANDS_H

#include "lfi.h"

/* Every command table of the shell is an array of lfi_cmddef (name,
 * handler, synopsis, help, keys), terminated by an entry with name NULL;
 * client and free_client are left NULL in the table and filled in by the
 * registration (sh_app_register: the application state, sh_app.h). The
 * tables: sh_command_table (the shell's own commands, below),
 * sh_bl_commands (sh_bl.h), sh_meas_commands (sh_meas.h),
 * sh_ext_commands (sh_ext.h), sh_diag_commands (sh_diag.h). */

/* Makes the application state and registers every table with it. Returns
 * 0, or -1 if out of memory or the interpreter refused a command. */
int sh_register_commands(lfi_interp *in);

/* The shell's own commands (help, exit, quit, version, write). */
extern const lfi_cmddef sh_command_table[];

/* Handlers of the shell's own commands. */
lfi_status sh_cmd_help(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_apropos(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_exit(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_version(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_write(lfi_interp *in, int argc, char **argv, void *client);

/* Key specs of the shell's own commands: what the handlers parse, and
 * what help and completion show. */
extern const lfi_keyspec sh_keys_help[];
extern const lfi_keyspec sh_keys_write[];

#endif
