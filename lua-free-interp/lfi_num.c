/* lfi_num.c: numbers. Parsing a word as an integer or a double, and
 * formatting doubles so that they read back exactly.
 *
 * Integers: optional sign, decimal digits, or 0x (hex) / 0b (binary).
 * A decimal integer too large for 64 bits reads as a double. Doubles are
 * C floating-point literals (1.5, 1e-3, .5); "inf" and "nan" are not
 * numbers. Blanks around the number are allowed. */
#include "lfi_int.h"
#include <ctype.h>
#include <limits.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Digits in base (16 or 2) at s; 1 and *v if all of s is such digits. */
static int lfi_parse_based(const char *s, size_t n, int base, long long *v)
{
	unsigned long long x = 0;
	if (!n)
		return 0;
	for (size_t k = 0; k < n; k++) {
		int c = (unsigned char)s[k], d;
		if (isdigit(c))
			d = c - '0';
		else if (isxdigit(c))
			d = tolower(c) - 'a' + 10;
		else
			return 0;
		if (d >= base || x > (unsigned long long)LLONG_MAX / (unsigned)base)
			return 0;
		x = x * (unsigned)base + (unsigned)d;
		if (x > (unsigned long long)LLONG_MAX)
			return 0;
	}
	*v = (long long)x;
	return 1;
}

/* Only the characters of a decimal floating-point literal. */
static int lfi_float_chars(const char *s, size_t n)
{
	int digits = 0;
	for (size_t k = 0; k < n; k++) {
		if (isdigit((unsigned char)s[k]))
			digits = 1;
		else if (!strchr(".eE+-", s[k]))
			return 0;
	}
	return digits;
}

int lfi_num_parse(const char *s, long long *iv, double *dv)
{
	while (isspace((unsigned char)*s))
		s++;
	size_t n = strlen(s);
	while (n && isspace((unsigned char)s[n - 1]))
		n--;
	if (!n)
		return 0;
	int neg = s[0] == '-';
	size_t k = (s[0] == '-' || s[0] == '+') ? 1 : 0;
	if (n - k > 2 && s[k] == '0' && (s[k + 1] == 'x' || s[k + 1] == 'X' || s[k + 1] == 'b' || s[k + 1] == 'B')) {
		long long v;
		int base = (s[k + 1] == 'x' || s[k + 1] == 'X') ? 16 : 2;
		if (!lfi_parse_based(s + k + 2, n - k - 2, base, &v))
			return 0;
		*iv = neg ? -v : v;
		return 1;
	}
	if (!lfi_float_chars(s + k, n - k))
		return 0;
	char *tmp = lfi_strndup(s, n), *end;
	if (!tmp)
		return 0;
	int r = 0;
	if (strspn(tmp + k, "0123456789") == n - k) {
		errno = 0;
		long long v = strtoll(tmp, &end, 10);
		if (errno == 0 && *end == 0) {
			*iv = v;
			free(tmp);
			return 1;
		}
	}
	errno = 0;
	double d = strtod(tmp, &end);
	if (*end == 0 && end != tmp && isfinite(d)) { /* 1e999 is not a number */
		*dv = d;
		r = 2;
	}
	free(tmp);
	return r;
}

/* Appends ".0" to a formatted double that would read as an integer. */
static void lfi_mark_double(char *buf)
{
	if (!strpbrk(buf, ".eEnN"))
		strcat(buf, ".0");
}

void lfi_num_format(double x, int precision, char *buf)
{
	if (isnan(x)) {
		strcpy(buf, "NaN");
		return;
	}
	if (isinf(x)) {
		strcpy(buf, x < 0 ? "-Inf" : "Inf");
		return;
	}
	if (precision > 0) {
		snprintf(buf, 32, "%.*g", precision > 17 ? 17 : precision, x);
	} else {
		for (int p = 15; p <= 17; p++) {
			snprintf(buf, 32, "%.*g", p, x);
			if (strtod(buf, NULL) == x)
				break;
		}
	}
	lfi_mark_double(buf);
}

const char *lfi_format_double(lfi_interp *in, double x, char *buf)
{
	lfi_num_format(x, in ? in->precision : 0, buf);
	return buf;
}

int lfi_bool_parse(const char *s, int *out)
{
	static const char *const yes[] = {"1", "yes", "on", "true", NULL};
	static const char *const no[] = {"0", "no", "off", "false", NULL};
	for (int k = 0; yes[k]; k++) {
		if (!strcasecmp(s, yes[k])) {
			*out = 1;
			return 1;
		}
		if (!strcasecmp(s, no[k])) {
			*out = 0;
			return 1;
		}
	}
	return 0;
}

/* Quotes a value for a message, cut to a readable length. */
static void lfi_error_value(lfi_interp *in, int argi, const char *what, const char *s)
{
	size_t n = strlen(s);
	if (n > 60)
		lfi_error_at_arg(in, argi, "expected %s, got '%.50s...'", what, s);
	else
		lfi_error_at_arg(in, argi, "expected %s, got '%s'", what, s);
}

int lfi_get_double(lfi_interp *in, const char *s, double *out, int argi)
{
	long long i;
	double d;
	switch (lfi_num_parse(s, &i, &d)) {
	case 1:
		*out = (double)i;
		return LFI_OK;
	case 2:
		*out = d;
		return LFI_OK;
	}
	lfi_error_value(in, argi, "a number", s);
	return LFI_ERROR;
}

int lfi_get_int(lfi_interp *in, const char *s, long long *out, int argi)
{
	/* 2.0 or 1e3 are integers too: expr's / gives doubles */
	if (lfi_num_int(s, out))
		return LFI_OK;
	lfi_error_value(in, argi, "an integer", s);
	return LFI_ERROR;
}

int lfi_num_int(const char *s, long long *out)
{
	double d;
	switch (lfi_num_parse(s, out, &d)) {
	case 1:
		return 1;
	case 2:
		if (d == floor(d) && fabs(d) < 9007199254740992.0) {
			*out = (long long)d;
			return 1;
		}
	}
	return 0;
}
