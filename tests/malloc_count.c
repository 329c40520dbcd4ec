/*
 * LD_PRELOAD allocation counter for the zero-allocation test of auv-target. Counts every
 * malloc, calloc, realloc and aligned allocation of the process (its LCM threads included)
 * and writes the total to $MALLOC_COUNT_FILE at exit. Runs of different length must give
 * the same total: nothing is allocated per cycle.
 */
#define _GNU_SOURCE
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t n, size_t m);
extern void *__libc_realloc(void *p, size_t n);
extern void *__libc_memalign(size_t a, size_t n);
extern void __libc_free(void *p);

static unsigned long long g_count;

static void bump(void)
{
    __atomic_add_fetch(&g_count, 1, __ATOMIC_RELAXED);
}

void *malloc(size_t n)
{
    bump();
    return __libc_malloc(n);
}

void *calloc(size_t n, size_t m)
{
    bump();
    return __libc_calloc(n, m);
}

void *realloc(void *p, size_t n)
{
    bump();
    return __libc_realloc(p, n);
}

void *memalign(size_t a, size_t n)
{
    bump();
    return __libc_memalign(a, n);
}

int posix_memalign(void **out, size_t a, size_t n)
{
    bump();
    *out = __libc_memalign(a, n);
    return *out ? 0 : 12; /* ENOMEM */
}

void *aligned_alloc(size_t a, size_t n)
{
    bump();
    return __libc_memalign(a, n);
}

void free(void *p)
{
    __libc_free(p);
}

__attribute__((destructor)) static void report(void)
{
    const unsigned long long n = __atomic_load_n(&g_count, __ATOMIC_RELAXED);
    const char *path = getenv("MALLOC_COUNT_FILE");
    if (path == NULL)
        return;
    FILE *f = fopen(path, "w");
    if (f != NULL) {
        fprintf(f, "%llu\n", n);
        fclose(f);
    }
}
