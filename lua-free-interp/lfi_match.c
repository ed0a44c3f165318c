/* lfi_match.c: glob-style matching for string match and info patterns:
 * * any string, ? one character, [abc] [a-z] a set, \x a literal x. */
#include "lfi_int.h"
#include <ctype.h>

static int lfi_fold(int c, int nocase)
{
	return nocase ? tolower(c) : c;
}

/* Matches the set at *pp (after '['); advances *pp past ']'. */
static int lfi_match_set(const char **pp, int c, int nocase)
{
	const char *p = *pp;
	int ok = 0;
	while (*p && *p != ']') {
		int lo = lfi_fold((unsigned char)*p, nocase), hi = lo;
		if (p[1] == '-' && p[2] && p[2] != ']') {
			hi = lfi_fold((unsigned char)p[2], nocase);
			p += 2;
		}
		if (c >= lo && c <= hi)
			ok = 1;
		p++;
	}
	*pp = *p ? p + 1 : p;
	return ok;
}

int lfi_match(const char *p, const char *s, int nocase)
{
	const char *star = NULL, *back = NULL;
	for (;;) {
		if (*p == '*') {
			while (*p == '*')
				p++;
			if (!*p)
				return 1;
			star = p;
			back = s;
			continue;
		}
		if (*s) {
			const char *q = p;
			int c = lfi_fold((unsigned char)*s, nocase), ok;
			if (*q == '?') {
				ok = 1;
				q++;
			} else if (*q == '[') {
				q++;
				ok = lfi_match_set(&q, c, nocase);
			} else {
				if (*q == '\\' && q[1])
					q++;
				ok = *q && lfi_fold((unsigned char)*q, nocase) == c;
				if (*q)
					q++;
			}
			if (ok) {
				p = q;
				s++;
				continue;
			}
		} else if (!*p)
			return 1;
		if (!star || !*back)
			return 0;
		p = star;
		s = ++back;
	}
}
