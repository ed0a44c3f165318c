/* lfi_list.c: lists. A list is a string of elements separated by white
 * space; an element with special characters is quoted in braces, or with
 * backslashes when braces would not balance. Splitting a joined list gives
 * back exactly the original elements. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <stdlib.h>
#include <string.h>

static int lfi_list_space(int c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/* A braced element at s[i] == '{'; returns the offset of its close brace. */
static long lfi_list_brace(const char *s, size_t n, size_t i)
{
	int depth = 0;
	for (; i < n; i++) {
		if (s[i] == '\\')
			i++;
		else if (s[i] == '{')
			depth++;
		else if (s[i] == '}' && --depth == 0)
			return (long)i;
	}
	return -1;
}

/* Decodes backslashes of s[a..b) into b. */
static void lfi_list_unescape(const char *s, size_t a, size_t e, lfi_buf *b)
{
	while (a < e) {
		if (s[a] == '\\') {
			int k = lfi_parse_backslash(s, a, e, b);
			a += k < 0 ? 2 : (size_t)k;
		} else {
			size_t j = a;
			while (j < e && s[j] != '\\')
				j++;
			lfi_buf_add(b, s + a, j - a);
			a = j;
		}
	}
}

/* Scans one element at s[*pos] (not a space) into b; 0 or an error. */
static const char *lfi_list_elem(const char *s, size_t n, size_t *pos, lfi_buf *b)
{
	size_t i = *pos, j;
	if (s[i] == '{') {
		long r = lfi_list_brace(s, n, i);
		if (r < 0)
			return "unmatched open brace in list";
		lfi_buf_add(b, s + i + 1, (size_t)r - i - 1);
		j = (size_t)r + 1;
		if (j < n && !lfi_list_space((unsigned char)s[j]))
			return "list element in braces followed by other characters";
	} else if (s[i] == '"') {
		j = i + 1;
		while (j < n && s[j] != '"')
			j += s[j] == '\\' ? 2 : 1;
		if (j >= n)
			return "unmatched open quote in list";
		lfi_list_unescape(s, i + 1, j, b);
		j++;
		if (j < n && !lfi_list_space((unsigned char)s[j]))
			return "list element in quotes followed by other characters";
	} else {
		j = i;
		while (j < n && !lfi_list_space((unsigned char)s[j]))
			j += (s[j] == '\\' && j + 1 < n) ? 2 : 1;
		lfi_list_unescape(s, i, j, b);
	}
	*pos = j;
	return NULL;
}

int lfi_list_split_n(const char *s, size_t n, char ***elems, const char **err)
{
	size_t cap = 0, cnt = 0, i = 0;
	char **v = NULL;
	lfi_buf b;
	*err = NULL;
	*elems = NULL;
	for (;;) {
		while (i < n && lfi_list_space((unsigned char)s[i]))
			i++;
		if (i >= n)
			break;
		if (cnt + 1 >= cap) {
			size_t nc = cap ? cap * 2 : 8;
			char **nv = nc <= LFI_MAX_LIST ? realloc(v, nc * sizeof *nv) : NULL;
			if (!nv) {
				*err = nc <= LFI_MAX_LIST ? "out of memory" : "list too long";
				break;
			}
			v = nv;
			cap = nc;
		}
		lfi_buf_init(&b);
		lfi_buf_add(&b, "", 0);
		*err = lfi_list_elem(s, n, &i, &b);
		if (!*err && b.err)
			*err = "out of memory";
		if (*err) {
			lfi_buf_free(&b);
			break;
		}
		v[cnt++] = lfi_buf_take(&b);
	}
	if (*err) {
		lfi_list_free(v, (int)cnt);
		return -1;
	}
	if (!v && !(v = malloc(sizeof *v))) {
		*err = "out of memory";
		return -1;
	}
	v[cnt] = NULL;
	*elems = v;
	return (int)cnt;
}

int lfi_list_split(lfi_interp *in, const char *list, char ***elems)
{
	const char *err;
	int n = lfi_list_split_n(list, strlen(list), elems, &err);
	if (n < 0 && in)
		lfi_error(in, "%s", err);
	return n;
}

void lfi_list_free(char **elems, int n)
{
	if (!elems)
		return;
	for (int i = 0; i < n; i++)
		free(elems[i]);
	free(elems);
}

/* Can e be quoted in braces and split back unchanged? */
static int lfi_brace_ok(const char *e, size_t n)
{
	int depth = 0;
	for (size_t i = 0; i < n; i++) {
		if (e[i] == '\\') {
			if (++i >= n)
				return 0;
		} else if (e[i] == '{')
			depth++;
		else if (e[i] == '}' && --depth < 0)
			return 0;
	}
	return depth == 0;
}

static int lfi_special(int c)
{
	return lfi_list_space(c) || strchr("{}[]$\";\\", c) != NULL;
}

int lfi_list_append(lfi_buf *b, const char *e, size_t n)
{
	if (b->len)
		lfi_buf_addc(b, ' ');
	size_t k = 0;
	while (k < n && !lfi_special((unsigned char)e[k]))
		k++;
	if (n && k == n && e[0] != '#')
		return lfi_buf_add(b, e, n);
	if (lfi_brace_ok(e, n)) {
		lfi_buf_addc(b, '{');
		lfi_buf_add(b, e, n);
		return lfi_buf_addc(b, '}');
	}
	for (k = 0; k < n; k++) {
		unsigned char c = (unsigned char)e[k];
		const char *esc = c == '\n' ? "\\n" : c == '\t' ? "\\t" : c == '\r' ? "\\r"
				: c == '\f' ? "\\f" : c == '\v' ? "\\v" : NULL;
		if (esc)
			lfi_buf_adds(b, esc);
		else {
			if (lfi_special(c) || (k == 0 && c == '#'))
				lfi_buf_addc(b, '\\');
			lfi_buf_addc(b, c);
		}
	}
	return b->err ? -1 : 0;
}

char *lfi_list_join(int n, char *const *elems)
{
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (int i = 0; i < n; i++)
		lfi_list_append(&b, elems[i], strlen(elems[i]));
	if (b.err) {
		lfi_buf_free(&b);
		return NULL;
	}
	return lfi_buf_take(&b);
}
