#include "eval/csvw.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "common/fmtd.h"
#include "common/log.h"

/* Rows are handed over in blocks of BLOCK_ROWS, into a ring of NBLOCKS. Of NWRITERS threads,
 * whichever is free takes the next block, formats it into a text buffer of its own, and writes
 * it with one fwrite when every earlier block has been written: the file is the bytes one thread
 * would write, in order. Two formatters, because the formatting (about 40 ns a number, 31
 * numbers a row) costs more than the simulation of the row with RK4, and one write per
 * block, because a fwrite per row through stdio's 4 KiB buffer made 5,600 write calls for
 * scenario 1's 23 MB (0.06-0.1 s of system time in a 0.12 s run). */
enum { BLOCK_ROWS = 512, NBLOCKS = 8, NWRITERS = 2 };

struct csvw {
    FILE *f;
    int ncols;
    unsigned char is_uint[CSVW_MAX_COLS];
    double *rows;      /* NBLOCKS blocks of BLOCK_ROWS rows of ncols values */
    int fill[NBLOCKS]; /* rows in each block handed over (0: free) */
    int head;          /* the block the simulation fills */
    int nrow;          /* rows filled in the head block */
    long handed;       /* blocks handed over so far; block s is rows + (s % NBLOCKS) */
    long claimed;      /* ... taken by a formatter */
    long written;      /* ... written: block s is written when written == s */
    int done;          /* no more rows */
    int err;           /* a write failed (errno) */
    pthread_mutex_t mu;
    pthread_cond_t cv; /* a block was handed over, claimed, written or freed; or done */
    int nth;           /* formatter threads started */
    pthread_t th[NWRITERS];
    size_t text_cap;      /* bytes of each text buffer: a block's longest text */
    char *text[NWRITERS]; /* each formatter's text */
};

/* Formats n rows at v into text; returns the bytes. */
static size_t format_block(const csvw_t *w, const double *v, int n, char *text)
{
    char *p = text;
    for (int r = 0; r < n; r++, v += w->ncols) {
        for (int i = 0; i < w->ncols; i++) {
            if (i > 0)
                *p++ = ',';
            p = w->is_uint[i] ? fmtd_put_uint(p, (unsigned)v[i]) : fmtd_put(p, v[i]);
        }
        *p++ = '\n';
    }
    return (size_t)(p - text);
}

struct writer_arg {
    csvw_t *w;
    char *text;
};

static void *writer(void *arg)
{
    csvw_t *w = ((struct writer_arg *)arg)->w;
    char *text = ((struct writer_arg *)arg)->text;
    free(arg);
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (w->claimed == w->handed && !w->done)
            pthread_cond_wait(&w->cv, &w->mu);
        if (w->claimed == w->handed)
            break; /* done, and nothing left */
        const long s = w->claimed++;
        const int b = (int)(s % NBLOCKS), n = w->fill[b];
        pthread_mutex_unlock(&w->mu);
        const size_t len =
            format_block(w, w->rows + (size_t)b * BLOCK_ROWS * (size_t)w->ncols, n, text);
        pthread_mutex_lock(&w->mu);
        while (w->written != s)
            pthread_cond_wait(&w->cv, &w->mu);
        pthread_mutex_unlock(&w->mu);
        /* alone here: no other block is written before written moves on */
        errno = 0;
        const int bad = fwrite(text, 1, len, w->f) != len;
        const int e = errno ? errno : EIO;
        pthread_mutex_lock(&w->mu);
        if (bad && w->err == 0)
            w->err = e;
        w->fill[b] = 0;
        w->written++;
        pthread_cond_broadcast(&w->cv);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

static void free_writer(csvw_t *w)
{
    for (int i = 0; i < NWRITERS; i++)
        free(w->text[i]);
    free(w->rows);
    free(w);
}

csvw_t *csvw_open(FILE *f, int ncols, const unsigned char *is_uint)
{
    if (ncols <= 0 || ncols > CSVW_MAX_COLS)
        return NULL;
    csvw_t *w = calloc(1, sizeof *w);
    if (w == NULL)
        return NULL;
    w->text_cap = (size_t)BLOCK_ROWS * ((size_t)ncols * (FMTD_MAX + 1) + 1);
    w->rows = malloc((size_t)NBLOCKS * BLOCK_ROWS * (size_t)ncols * sizeof *w->rows);
    int ok = w->rows != NULL;
    for (int i = 0; ok && i < NWRITERS; i++)
        ok = (w->text[i] = malloc(w->text_cap)) != NULL;
    if (!ok) {
        free_writer(w);
        return NULL;
    }
    int rc;
    w->f = f;
    w->ncols = ncols;
    memcpy(w->is_uint, is_uint, (size_t)ncols);
    if ((rc = pthread_mutex_init(&w->mu, NULL)) != 0) {
        log_warn("csv writer: pthread_mutex_init failed (%s): the rows are written in line",
                 strerror(rc));
        free_writer(w);
        return NULL;
    }
    rc = pthread_cond_init(&w->cv, NULL);
    if (rc != 0) {
        log_warn("csv writer: pthread_cond_init failed (%s): the rows are written in line",
                 strerror(rc));
        pthread_mutex_destroy(&w->mu);
        free_writer(w);
        return NULL;
    }
    /* one formatter is enough to be correct; a second is for speed */
    for (int i = 0; i < NWRITERS; i++) {
        struct writer_arg *a = malloc(sizeof *a);
        rc = a == NULL ? ENOMEM : 0;
        if (a != NULL) {
            a->w = w;
            a->text = w->text[i];
            rc = pthread_create(&w->th[w->nth], NULL, writer, a);
            if (rc != 0)
                free(a);
        }
        if (rc != 0)
            break;
        w->nth++;
    }
    if (w->nth > 0 && w->nth < NWRITERS)
        log_warn("csv writer: a second formatter thread could not start (%s): one formats",
                 strerror(rc));
    if (w->nth == 0) {
        log_warn("csv writer: no thread (%s): the rows are written in line", strerror(rc));
        pthread_cond_destroy(&w->cv);
        pthread_mutex_destroy(&w->mu);
        free_writer(w);
        return NULL;
    }
    return w;
}

double *csvw_row(csvw_t *w)
{
    return w->rows + ((size_t)w->head * BLOCK_ROWS + (size_t)w->nrow) * (size_t)w->ncols;
}

/* Hands the head block over (with its nrow rows) and waits for the next one to be free. */
static void hand_over(csvw_t *w)
{
    pthread_mutex_lock(&w->mu);
    w->fill[w->head] = w->nrow;
    w->handed++;
    pthread_cond_broadcast(&w->cv);
    w->head = (w->head + 1) % NBLOCKS;
    while (w->fill[w->head] != 0)
        pthread_cond_wait(&w->cv, &w->mu);
    pthread_mutex_unlock(&w->mu);
    w->nrow = 0;
}

void csvw_commit(csvw_t *w)
{
    if (++w->nrow == BLOCK_ROWS)
        hand_over(w);
}

int csvw_close(csvw_t *w)
{
    if (w->nrow > 0)
        hand_over(w);
    pthread_mutex_lock(&w->mu);
    w->done = 1;
    pthread_cond_broadcast(&w->cv);
    pthread_mutex_unlock(&w->mu);
    for (int i = 0; i < w->nth; i++)
        pthread_join(w->th[i], NULL);
    const int err = w->err;
    pthread_cond_destroy(&w->cv);
    pthread_mutex_destroy(&w->mu);
    free_writer(w);
    if (err != 0) {
        errno = err;
        return -1;
    }
    return 0;
}
