/* lfi_utf8.c: UTF-8 validation and character counting. Strings are bytes;
 * string commands count characters, treating an invalid byte as one. */
#include "lfi_int.h"

/* Length of a valid UTF-8 sequence at s, or 0 if it is not valid. */
static int lfi_utf8_valid(const unsigned char *s, size_t n)
{
	unsigned c = s[0];
	int k;
	unsigned min;
	if (c < 0x80)
		return 1;
	if (c >= 0xc2 && c <= 0xdf) {
		k = 2;
		min = 0x80;
	} else if (c >= 0xe0 && c <= 0xef) {
		k = 3;
		min = 0x800;
	} else if (c >= 0xf0 && c <= 0xf4) {
		k = 4;
		min = 0x10000;
	} else
		return 0;
	if ((size_t)k > n)
		return 0;
	unsigned cp = c & (0x7f >> k);
	for (int i = 1; i < k; i++) {
		if ((s[i] & 0xc0) != 0x80)
			return 0;
		cp = (cp << 6) | (s[i] & 0x3f);
	}
	if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
		return 0;
	return k;
}

size_t lfi_utf8_check(const char *s, size_t len)
{
	size_t i = 0;
	while (i < len) {
		int k = lfi_utf8_valid((const unsigned char *)s + i, len - i);
		if (!k)
			return i;
		i += (size_t)k;
	}
	return len;
}

int lfi_utf8_len(const char *s, size_t n)
{
	int k = lfi_utf8_valid((const unsigned char *)s, n);
	return k ? k : 1;
}

int lfi_utf8_encode(unsigned cp, char *out)
{
	if (cp < 0x80) {
		out[0] = (char)cp;
		return 1;
	}
	if (cp < 0x800) {
		out[0] = (char)(0xc0 | (cp >> 6));
		out[1] = (char)(0x80 | (cp & 0x3f));
		return 2;
	}
	if (cp >= 0xd800 && cp <= 0xdfff)
		cp = 0xfffd;
	if (cp < 0x10000) {
		out[0] = (char)(0xe0 | (cp >> 12));
		out[1] = (char)(0x80 | ((cp >> 6) & 0x3f));
		out[2] = (char)(0x80 | (cp & 0x3f));
		return 3;
	}
	if (cp > 0x10ffff)
		cp = 0xfffd;
	out[0] = (char)(0xf0 | (cp >> 18));
	out[1] = (char)(0x80 | ((cp >> 12) & 0x3f));
	out[2] = (char)(0x80 | ((cp >> 6) & 0x3f));
	out[3] = (char)(0x80 | (cp & 0x3f));
	return 4;
}

size_t lfi_utf8_count(const char *s, size_t n)
{
	size_t c = 0, i = 0;
	while (i < n) {
		i += (size_t)lfi_utf8_len(s + i, n - i);
		c++;
	}
	return c;
}

size_t lfi_utf8_offset(const char *s, size_t n, size_t ci)
{
	size_t i = 0;
	while (i < n && ci > 0) {
		i += (size_t)lfi_utf8_len(s + i, n - i);
		ci--;
	}
	return i;
}
