/* libcsmp_mpi.so: the few MPI calls `csmp sweep` makes under mpirun, behind a C interface.
 * csmp loads it (dlopen) only when it finds itself started by an MPI launcher, so csmp itself
 * never links libmpi: a run outside MPI pays nothing at start-up, and csmp works on a
 * machine without MPI. Worker threads never call MPI; only the main thread does
 * (MPI_THREAD_FUNNELED). Messages are sent in pieces of at most 1 GiB (MPI's counts are int).
 */
#include <mpi.h>
#include <stdlib.h>

#define PIECE (1 << 30)

int csmp_mpi_init(int* rank, int* size) {
    int provided = 0;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return 1;
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return 0;
}

int csmp_mpi_send(const char* data, unsigned long long n, int dest) {
    if (MPI_Send(&n, 1, MPI_UNSIGNED_LONG_LONG, dest, 1, MPI_COMM_WORLD) != MPI_SUCCESS) return 1;
    for (unsigned long long done = 0; done < n;) {
        int piece = (int)(n - done < PIECE ? n - done : PIECE);
        if (MPI_Send(data + done, piece, MPI_BYTE, dest, 2, MPI_COMM_WORLD) != MPI_SUCCESS)
            return 1;
        done += (unsigned long long)piece;
    }
    return 0;
}

/* Receives what csmp_mpi_send sent from `source` into a malloc'd buffer (free it with
 * csmp_mpi_free). */
int csmp_mpi_recv(int source, char** data, unsigned long long* n) {
    *data = NULL;
    if (MPI_Recv(n, 1, MPI_UNSIGNED_LONG_LONG, source, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
        MPI_SUCCESS)
        return 1;
    *data = (char*)malloc(*n ? *n : 1);
    if (!*data) return 1;
    for (unsigned long long done = 0; done < *n;) {
        int piece = (int)(*n - done < PIECE ? *n - done : PIECE);
        if (MPI_Recv(*data + done, piece, MPI_BYTE, source, 2, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE) != MPI_SUCCESS)
            return 1;
        done += (unsigned long long)piece;
    }
    return 0;
}

void csmp_mpi_free(char* data) {
    free(data);
}

/* The largest exit code of any rank, known to every rank. */
int csmp_mpi_max(int value) {
    int out = value;
    MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

int csmp_mpi_finalize(void) {
    return MPI_Finalize() == MPI_SUCCESS ? 0 : 1;
}

void csmp_mpi_abort(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
}
