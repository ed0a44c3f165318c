/* lfi_parse.c: the lexer. Splits a script into commands and words, finds
 * the ends of braces, quotes, brackets and variable names, and decodes
 * backslash escapes. It never evaluates anything: the evaluator calls it
 * and substitutes the words it finds.
 *
 * Inside [brackets] a ']' at a word boundary ends the nested script; at
 * the top level it is an ordinary character. */
#include "lfi_int.h"
#include <ctype.h>
#include <string.h>

int lfi_is_blank(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

void lfi_parse_init(lfi_parser *p, const char *text, size_t len)
{
	p->text = text;
	p->len = len;
	p->pos = 0;
	p->depth = 0;
	p->err = NULL;
	p->err_off = 0;
	p->err_inner = (size_t)-1;
}

static long lfi_parse_fail(lfi_parser *p, size_t off, const char *msg)
{
	p->err = msg;
	p->err_off = off;
	return -1;
}

/* A backslash-newline at i: a word separator. */
static int lfi_bsnl(const lfi_parser *p, size_t i)
{
	return i + 1 < p->len && p->text[i] == '\\' && p->text[i + 1] == '\n';
}

/* Skips blanks and backslash-newlines between words. */
static size_t lfi_skip_space(const lfi_parser *p, size_t i)
{
	while (i < p->len) {
		if (lfi_is_blank((unsigned char)p->text[i]))
			i++;
		else if (lfi_bsnl(p, i))
			i += 2;
		else
			break;
	}
	return i;
}

/* A character that ends a word: blank, newline, ';' (and ']' in brackets). */
static int lfi_word_end(const lfi_parser *p, size_t i, int br)
{
	if (i >= p->len)
		return 1;
	int c = (unsigned char)p->text[i];
	return lfi_is_blank(c) || c == '\n' || c == ';' || (br && c == ']') || lfi_bsnl(p, i);
}

/* Skips separators and comments up to the first word of a command. */
static size_t lfi_cmd_start(const lfi_parser *p, size_t i)
{
	for (;;) {
		while (i < p->len && (lfi_is_blank((unsigned char)p->text[i]) || p->text[i] == '\n' ||
				      p->text[i] == ';' || lfi_bsnl(p, i)))
			i += lfi_bsnl(p, i) ? 2 : 1;
		if (i >= p->len || p->text[i] != '#')
			return i;
		while (i < p->len && p->text[i] != '\n')
			i += (p->text[i] == '\\' && i + 1 < p->len) ? 2 : 1;
	}
}

long lfi_parse_varname(lfi_parser *p, size_t dollar, size_t end, size_t *ns, size_t *ne)
{
	const char *t = p->text;
	size_t j = dollar + 1;
	if (j < end && t[j] == '{') {
		const char *close = memchr(t + j + 1, '}', end - j - 1);
		if (!close)
			return lfi_parse_fail(p, j, "missing close-brace for variable name");
		*ns = j + 1;
		*ne = (size_t)(close - t);
		return (long)(*ne + 1);
	}
	while (j < end) {
		unsigned char c = (unsigned char)t[j];
		if (isalnum(c) || c == '_')
			j++;
		else if (c == ':' && j + 1 < end && t[j + 1] == ':')
			j += 2;
		else
			break;
	}
	if (j == dollar + 1)
		return 0;
	*ns = dollar + 1;
	*ne = j;
	return (long)j;
}

/* Skips a '$' reference at i; returns the offset after it. */
static long lfi_skip_dollar(lfi_parser *p, size_t i)
{
	size_t ns, ne;
	long r = lfi_parse_varname(p, i, p->len, &ns, &ne);
	if (r < 0)
		return -1;
	return r ? r : (long)i + 1;
}

/* Is the character at j escaped by an odd run of backslashes? */
static int lfi_escaped(const lfi_parser *p, size_t j, size_t from)
{
	size_t n = 0;
	while (j > from + n && p->text[j - 1 - n] == '\\')
		n++;
	return n % 2;
}

/* The last '{' after open that is never closed: where the user most
 * likely forgot a '}' (the opening brace itself is reported too). */
static size_t lfi_inner_open(const lfi_parser *p, size_t open)
{
	int close = 0;
	for (size_t j = p->len; j-- > open + 1;) {
		char c = p->text[j];
		if ((c != '{' && c != '}') || lfi_escaped(p, j, open))
			continue;
		if (c == '}')
			close++;
		else if (close-- == 0)
			return j;
	}
	return (size_t)-1;
}

/* Skips a substitution, [command] or $variable, at i; returns the offset
 * after it. Quoted and bare words both contain them. */
static long lfi_skip_subst(lfi_parser *p, size_t i)
{
	if (p->text[i] == '$')
		return lfi_skip_dollar(p, i);
	long r = lfi_parse_bracket(p, i);
	return r < 0 ? -1 : r + 1;
}

/* {braced} word at open; returns the offset of the close brace. */
static long lfi_scan_brace(lfi_parser *p, size_t open)
{
	int depth = 1;
	size_t i = open + 1;
	while (i < p->len) {
		char c = p->text[i];
		if (c == '\\') {
			i += 2;
			continue;
		}
		if (c == '{')
			depth++;
		else if (c == '}' && --depth == 0)
			return (long)i;
		i++;
	}
	if (depth > 1)
		p->err_inner = lfi_inner_open(p, open);
	return lfi_parse_fail(p, open, "missing close-brace");
}

/* "quoted" word at open; returns the offset of the close quote. */
static long lfi_scan_quote(lfi_parser *p, size_t open)
{
	size_t i = open + 1;
	while (i < p->len) {
		char c = p->text[i];
		long r;
		if (c == '"')
			return (long)i;
		if (c == '\\') {
			i += 2;
		} else if (c == '[' || c == '$') {
			if ((r = lfi_skip_subst(p, i)) < 0)
				return -1;
			i = (size_t)r;
		} else
			i++;
	}
	return lfi_parse_fail(p, open, "missing close-quote");
}

/* A bare word starting at i; returns its end. */
static long lfi_scan_bare(lfi_parser *p, size_t i, int br)
{
	while (!lfi_word_end(p, i, br)) {
		char c = p->text[i];
		long r;
		if (c == '\\') {
			i = i + 2 < p->len ? i + 2 : p->len;
		} else if (c == '[' || c == '$') {
			if ((r = lfi_skip_subst(p, i)) < 0)
				return -1;
			i = (size_t)r;
		} else
			i++;
	}
	return (long)i;
}

/* NAME={ or NAME=" at i: returns the offset of the brace or quote, or 0. */
static size_t lfi_key_prefix(const lfi_parser *p, size_t i)
{
	const char *t = p->text;
	if (!isalpha((unsigned char)t[i]) && t[i] != '_')
		return 0;
	while (i < p->len && (isalnum((unsigned char)t[i]) || t[i] == '_' || t[i] == '-' || t[i] == '.'))
		i++;
	if (i + 1 < p->len && t[i] == '=' && (t[i + 1] == '{' || t[i + 1] == '"'))
		return i + 1;
	return 0;
}

/* The braced or quoted part opening at q (a whole word, or the value of a
 * key=): its contents, its end, and nothing glued after it; 1, or -1 with
 * the parse error set. */
static int lfi_quoted_word(lfi_parser *p, lfi_word *w, size_t q, int br)
{
	char c = p->text[q];
	int r = c == '{' ? lfi_scan_brace(p, q) : lfi_scan_quote(p, q);
	if (r < 0)
		return -1;
	w->cstart = q + 1;
	w->cend = (size_t)r;
	w->end = (size_t)r + 1;
	if (!lfi_word_end(p, w->end, br))
		return (int)lfi_parse_fail(p, w->end, c == '{' ? "extra characters after close-brace"
								: "extra characters after close-quote");
	return 1;
}

/* Scans the word at i (not blank, not a separator) into w. */
static int lfi_scan_word(lfi_parser *p, size_t i, int br, lfi_word *w)
{
	char c = p->text[i];
	long r;
	if (c == '{' && i + 3 < p->len && !memcmp(p->text + i, "{*}", 3) && !lfi_word_end(p, i + 3, br)) {
		if (lfi_scan_word(p, i + 3, br, w) < 0)
			return -1;
		w->start = i;
		w->expand = 1;
		return 1;
	}
	w->start = i;
	w->expand = 0;
	if (c == '{' || c == '"') {
		w->kind = c == '{' ? LFI_W_BRACE : LFI_W_QUOTE;
		return lfi_quoted_word(p, w, i, br);
	}
	size_t q = lfi_key_prefix(p, i);
	if (q) {
		w->kind = LFI_W_KEY;
		w->qopen = q;
		return lfi_quoted_word(p, w, q, br);
	}
	w->kind = LFI_W_BARE;
	if ((r = lfi_scan_bare(p, i, br)) < 0)
		return -1;
	w->cstart = i;
	w->cend = w->end = (size_t)r;
	return 1;
}

long lfi_parse_bracket(lfi_parser *p, size_t open)
{
	if (++p->depth > LFI_MAX_NEST)
		return lfi_parse_fail(p, open, "too many nested brackets");
	size_t i = open + 1;
	for (;;) {
		i = lfi_cmd_start(p, i);
		if (i < p->len && p->text[i] == ']')
			break;
		for (;;) {
			i = lfi_skip_space(p, i);
			if (i >= p->len)
				return lfi_parse_fail(p, open, "missing close-bracket");
			char c = p->text[i];
			if (c == '\n' || c == ';' || c == ']')
				break;
			lfi_word w;
			if (lfi_scan_word(p, i, 1, &w) < 0)
				return -1;
			i = w.end;
		}
		if (p->text[i] == ']')
			break;
	}
	p->depth--;
	return (long)i;
}

int lfi_parse_command(lfi_parser *p)
{
	p->pos = lfi_cmd_start(p, p->pos);
	return p->pos < p->len;
}

int lfi_parse_word(lfi_parser *p, lfi_word *w)
{
	p->pos = lfi_skip_space(p, p->pos);
	if (p->pos >= p->len || p->text[p->pos] == '\n' || p->text[p->pos] == ';')
		return 0;
	if (lfi_scan_word(p, p->pos, 0, w) < 0)
		return -1;
	p->pos = w->end;
	return 1;
}

/* Value of hex digit c, or -1. */
static int lfi_hexval(int c)
{
	if (c >= '0' && c <= '9')
		return c - '0';
	if (c >= 'a' && c <= 'f')
		return c - 'a' + 10;
	if (c >= 'A' && c <= 'F')
		return c - 'A' + 10;
	return -1;
}

/* \xHH, \uHHHH, \UHHHHHHHH at s[i]: max hex digits. */
static int lfi_bs_hex(const char *s, size_t i, size_t end, int max, lfi_buf *b)
{
	unsigned cp = 0;
	int k = 0;
	while (k < max && i + 2 + k < end && lfi_hexval((unsigned char)s[i + 2 + k]) >= 0)
		cp = cp * 16 + (unsigned)lfi_hexval((unsigned char)s[i + 2 + (k++)]);
	if (k == 0) {
		lfi_buf_addc(b, s[i + 1]);
		return 2;
	}
	if (cp == 0)
		return -1;
	char u[4];
	lfi_buf_add(b, u, (size_t)lfi_utf8_encode(cp, u));
	return 2 + k;
}

int lfi_parse_backslash(const char *s, size_t i, size_t end, lfi_buf *b)
{
	if (i + 1 >= end) {
		lfi_buf_addc(b, '\\');
		return 1;
	}
	char c = s[i + 1];
	const char *from = "ntrabfv", *to = "\n\t\r\a\b\f\v";
	const char *k = strchr(from, c);
	if (c && k) {
		lfi_buf_addc(b, to[k - from]);
		return 2;
	}
	if (c == '\n') {
		size_t j = i + 2;
		while (j < end && (s[j] == ' ' || s[j] == '\t'))
			j++;
		lfi_buf_addc(b, ' ');
		return (int)(j - i);
	}
	if (c == 'x')
		return lfi_bs_hex(s, i, end, 2, b);
	if (c == 'u')
		return lfi_bs_hex(s, i, end, 4, b);
	if (c == 'U')
		return lfi_bs_hex(s, i, end, 8, b);
	int n = lfi_utf8_len(s + i + 1, end - i - 1);
	lfi_buf_add(b, s + i + 1, (size_t)n);
	return 1 + n;
}

/* Does the text end inside a backslash continuation? */
static int lfi_trailing_backslash(const char *text, size_t len)
{
	if (len && text[len - 1] == '\n')
		len--;
	size_t n = 0;
	while (n < len && text[len - 1 - n] == '\\')
		n++;
	return n % 2;
}

int lfi_complete(const char *text, size_t len)
{
	lfi_parser p;
	lfi_word w;
	if (lfi_trailing_backslash(text, len))
		return 0;
	lfi_parse_init(&p, text, len);
	while (lfi_parse_command(&p)) {
		int r;
		while ((r = lfi_parse_word(&p, &w)) > 0)
			;
		if (r < 0)
			return strncmp(p.err, "missing", 7) != 0;
	}
	return 1;
}
