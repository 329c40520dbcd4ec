/**
 * @file csvw.h
 * @brief A run's CSV rows, formatted and written on threads of their own.
 *
 * The numbers of a row, each the shortest decimal that reads back to its double
 * (common/fmtd.h), cost more than the simulation of its sample with RK4; two formatter
 * threads do that beside the simulation, a block each in turn. The rows come out in order,
 * byte for byte as one thread would write them, one write per block. Rows are handed over in
 * blocks: the simulation waits only when every block is full.
 */
#ifndef AUV_CSVW_H
#define AUV_CSVW_H

#include <stdio.h>

#define CSVW_MAX_COLS 48

typedef struct csvw csvw_t;

/**
 * Starts the writer on f (the header already written) for rows of ncols values; column i is
 * written as an unsigned integer where is_uint[i] is non-zero, else as a double.
 * @return the writer, or NULL (out of memory, no thread; logged) when the caller should write
 *         the rows itself
 */
csvw_t *csvw_open(FILE *f, int ncols, const unsigned char *is_uint);
/** The next row's ncols slots, to fill before csvw_commit. */
double *csvw_row(csvw_t *w);
/** Hands the row filled over. */
void csvw_commit(csvw_t *w);
/**
 * Writes the rows still held, stops the thread and frees the writer.
 * @return 0, or -1 when a write failed (errno as fwrite left it). What stdio still buffers
 *         after the last block (under its buffer's size) is the caller's to flush and check
 *         (fflush, fclose), as for anything else written to f.
 */
int csvw_close(csvw_t *w);

#endif
