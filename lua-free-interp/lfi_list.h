/* lfi_list.h: internal list helpers (see lfi_list.c). */
#ifndef LFI_LIST_H
#define LFI_LIST_H
#include "lfi_int.h"

/* Splits s[0..n); -1 with *err set to a message. */
int lfi_list_split_n(const char *s, size_t n, char ***elems, const char **err);
/* Appends element e (n bytes) to the list in b, quoted as needed. */
int lfi_list_append(lfi_buf *b, const char *e, size_t n);

#endif
