#include "par.h"

#include "log.h"

#ifdef AUV_MPI
#include <mpi.h>
#include <stdlib.h>

static int rank_ = 0, size_ = 1;

int par_init(int *argc, char ***argv)
{
    const int rc = MPI_Init(argc, argv);
    if (rc != MPI_SUCCESS) {
        log_error("MPI_Init failed (error %d)", rc);
        return -1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    return 0;
}

void par_finalize(void)
{
    MPI_Finalize();
}

void par_abort(int code)
{
    MPI_Abort(MPI_COMM_WORLD, code);
    exit(code);
}

int par_mpi(void)
{
    return 1;
}

int par_allgather(double *buf, size_t n, size_t len)
{
    if (size_ == 1)
        return 0;
    int *counts = malloc((size_t)size_ * sizeof *counts);
    int *displs = malloc((size_t)size_ * sizeof *displs);
    if (counts == NULL || displs == NULL) {
        free(counts);
        free(displs);
        log_error("par_allgather: out of memory");
        return -1;
    }
    for (int r = 0; r < size_; r++) {
        const size_t lo = n * (size_t)r / (size_t)size_, hi = n * (size_t)(r + 1) / (size_t)size_;
        counts[r] = (int)((hi - lo) * len);
        displs[r] = (int)(lo * len);
    }
    const int rc = MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, buf, counts, displs,
                                  MPI_DOUBLE, MPI_COMM_WORLD);
    free(counts);
    free(displs);
    if (rc != MPI_SUCCESS) {
        log_error("MPI_Allgatherv failed (error %d)", rc);
        return -1;
    }
    return 0;
}

int par_max_int(int v)
{
    int out = v;
    MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
}
#else
#include <stdlib.h>

static const int rank_ = 0, size_ = 1;

int par_init(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    return 0;
}

void par_finalize(void) {}

void par_abort(int code)
{
    exit(code);
}

int par_mpi(void)
{
    return 0;
}

int par_allgather(double *buf, size_t n, size_t len)
{
    (void)buf;
    (void)n;
    (void)len;
    return 0;
}

int par_max_int(int v)
{
    return v;
}
#endif

int par_rank(void)
{
    return rank_;
}

int par_size(void)
{
    return size_;
}

void par_block(size_t n, size_t *lo, size_t *hi)
{
    *lo = n * (size_t)rank_ / (size_t)size_;
    *hi = n * (size_t)(rank_ + 1) / (size_t)size_;
}
