/* lfi_map.c: hash maps from strings to pointers (commands, variables). */
#include "lfi_int.h"
#include <stdlib.h>
#include <string.h>

/* FNV-1a hash of a C string. */
static size_t lfi_hash(const char *s)
{
	size_t h = 2166136261u;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

void lfi_map_init(lfi_map *m)
{
	m->tab = NULL;
	m->size = m->count = 0;
}

void lfi_map_free(lfi_map *m, void (*freeval)(void *))
{
	for (size_t i = 0; i < m->size; i++) {
		lfi_entry *e = m->tab[i];
		while (e) {
			lfi_entry *next = e->next;
			if (freeval)
				freeval(e->val);
			free(e->key);
			free(e);
			e = next;
		}
	}
	free(m->tab);
	lfi_map_init(m);
}

static lfi_entry **lfi_map_slot(const lfi_map *m, const char *key)
{
	if (!m->size)
		return NULL;
	lfi_entry **p = &m->tab[lfi_hash(key) & (m->size - 1)];
	while (*p && strcmp((*p)->key, key))
		p = &(*p)->next;
	return p;
}

void *lfi_map_get(const lfi_map *m, const char *key)
{
	lfi_entry **p = lfi_map_slot(m, key);
	return p && *p ? (*p)->val : NULL;
}

/* Doubles the table when it is full. */
static int lfi_map_rehash(lfi_map *m)
{
	size_t size = m->size ? m->size * 2 : 16;
	lfi_entry **tab = calloc(size, sizeof *tab);
	if (!tab)
		return -1;
	for (size_t i = 0; i < m->size; i++) {
		lfi_entry *e = m->tab[i];
		while (e) {
			lfi_entry *next = e->next;
			size_t h = lfi_hash(e->key) & (size - 1);
			e->next = tab[h];
			tab[h] = e;
			e = next;
		}
	}
	free(m->tab);
	m->tab = tab;
	m->size = size;
	return 0;
}

int lfi_map_put(lfi_map *m, const char *key, void *val, void **old)
{
	if (old)
		*old = NULL;
	lfi_entry **p = lfi_map_slot(m, key);
	if (p && *p) {
		if (old)
			*old = (*p)->val;
		(*p)->val = val;
		return 0;
	}
	if (m->count >= m->size && lfi_map_rehash(m))
		return -1;
	lfi_entry *e = malloc(sizeof *e);
	if (!e)
		return -1;
	e->key = lfi_strdup(key);
	if (!e->key) {
		free(e);
		return -1;
	}
	e->val = val;
	size_t h = lfi_hash(key) & (m->size - 1);
	e->next = m->tab[h];
	m->tab[h] = e;
	m->count++;
	return 0;
}

void *lfi_map_del(lfi_map *m, const char *key)
{
	lfi_entry **p = lfi_map_slot(m, key);
	if (!p || !*p)
		return NULL;
	lfi_entry *e = *p;
	void *val = e->val;
	*p = e->next;
	free(e->key);
	free(e);
	m->count--;
	return val;
}

static int lfi_entry_cmp(const void *a, const void *b)
{
	const lfi_entry *x = *(lfi_entry *const *)a, *y = *(lfi_entry *const *)b;
	return strcmp(x->key, y->key);
}

lfi_entry **lfi_map_sorted(const lfi_map *m, size_t *n)
{
	*n = 0;
	if (!m->count)
		return NULL;
	lfi_entry **v = malloc(m->count * sizeof *v);
	if (!v)
		return NULL;
	for (size_t i = 0; i < m->size; i++)
		for (lfi_entry *e = m->tab[i]; e; e = e->next)
			v[(*n)++] = e;
	qsort(v, *n, sizeof *v, lfi_entry_cmp);
	return v;
}
