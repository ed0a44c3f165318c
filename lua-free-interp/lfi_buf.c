/* lfi_buf.c: growing byte strings with a size limit, and string helpers. */
#include "lfi_int.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lfi_buf_init(lfi_buf *b)
{
	b->s = NULL;
	b->len = b->cap = 0;
	b->err = 0;
}

void lfi_buf_free(lfi_buf *b)
{
	free(b->s);
	lfi_buf_init(b);
}

/* Empties b but keeps its memory. */
void lfi_buf_clear(lfi_buf *b)
{
	b->len = 0;
	b->err = 0;
	if (b->s)
		b->s[0] = 0;
}

/* Makes room for n more bytes plus the NUL. */
static int lfi_buf_grow(lfi_buf *b, size_t n)
{
	if (b->err)
		return -1;
	if (n > LFI_MAX_LEN || b->len + n > LFI_MAX_LEN) {
		b->err = 2;
		return -1;
	}
	size_t need = b->len + n + 1;
	if (need <= b->cap)
		return 0;
	size_t cap = b->cap ? b->cap : 32;
	while (cap < need)
		cap *= 2;
	char *s = realloc(b->s, cap);
	if (!s) {
		b->err = 1;
		return -1;
	}
	b->s = s;
	b->cap = cap;
	return 0;
}

int lfi_buf_add(lfi_buf *b, const char *s, size_t n)
{
	if (lfi_buf_grow(b, n))
		return -1;
	if (n)
		memcpy(b->s + b->len, s, n);
	b->len += n;
	b->s[b->len] = 0;
	return 0;
}

int lfi_buf_adds(lfi_buf *b, const char *s)
{
	return lfi_buf_add(b, s, strlen(s));
}

int lfi_buf_addc(lfi_buf *b, int c)
{
	char ch = (char)c;
	return lfi_buf_add(b, &ch, 1);
}

int lfi_buf_vprintf(lfi_buf *b, const char *fmt, va_list ap)
{
	va_list aq;
	va_copy(aq, ap);
	int n = vsnprintf(NULL, 0, fmt, aq);
	va_end(aq);
	if (n < 0 || lfi_buf_grow(b, (size_t)n))
		return -1;
	vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
	b->len += (size_t)n;
	return 0;
}

int lfi_buf_printf(lfi_buf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int r = lfi_buf_vprintf(b, fmt, ap);
	va_end(ap);
	return r;
}

/* The contents as a C string; "" for an empty buffer. */
const char *lfi_buf_str(const lfi_buf *b)
{
	return b->s ? b->s : "";
}

/* Hands the contents over as a malloc'd string (NULL if out of memory). */
char *lfi_buf_take(lfi_buf *b)
{
	char *s = b->s;
	if (!s)
		s = lfi_strdup("");
	lfi_buf_init(b);
	return s;
}

char *lfi_strndup(const char *s, size_t n)
{
	char *d = malloc(n + 1);
	if (!d)
		return NULL;
	memcpy(d, s, n);
	d[n] = 0;
	return d;
}

char *lfi_strdup(const char *s)
{
	return lfi_strndup(s, strlen(s));
}

lfi_status lfi_buf_fail(lfi_interp *in, const lfi_buf *b)
{
	if (b->err == 2)
		lfi_error(in, "value too long (limit %zu MiB)", LFI_MAX_LEN >> 20);
	else
		lfi_error(in, "out of memory");
	return LFI_ERROR;
}

lfi_status lfi_result_take(lfi_interp *in, lfi_buf *b)
{
	if (b->err) {
		lfi_buf_fail(in, b);
		lfi_buf_free(b);
		return LFI_ERROR;
	}
	lfi_buf_free(&in->result);
	in->result = *b;
	return LFI_OK;
}
