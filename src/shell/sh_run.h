/* sh_run.h: the non-interactive ways to run commands, and reporting. */
#ifndef SH_RUN_H
#define SH_RUN_H

#include "lfi.h"
#include <stdio.h>

/* Exit statuses of bladesh. */
enum { SH_EXIT_OK = 0, SH_EXIT_ERROR = 1, SH_EXIT_USAGE = 2, SH_EXIT_INTERRUPT = 130 };

/* After an evaluation: prints the error report (or the misuse of
 * break/continue) to stderr, stdout flushed first. Returns 0 if st is a
 * success (LFI_OK or LFI_RETURN), 1 otherwise. */
int sh_report(lfi_interp *in, lfi_status st);

/* Prints "bladesh: " and the formatted message to stderr, stdout first. */
void sh_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Runs a script file; returns the exit status. */
int sh_run_file(lfi_interp *in, const char *path);
/* Runs text (the -c argument); name is used in messages. */
int sh_run_string(lfi_interp *in, const char *text, const char *name);
/* Reads commands from f, evaluating each as soon as it is complete. */
int sh_run_stream(lfi_interp *in, FILE *f, const char *name);

#endif
