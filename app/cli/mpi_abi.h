#pragma once
// The C interface of the MPI plugin (libmvreid_mpi.so, cli/plugin/): the few MPI calls the CLI's
// work sharing makes (cli/mpi_work_sharing.cpp), on MPI_COMM_WORLD. Open MPI's libmpi and the
// libraries behind it (open-rte, open-pal, hwloc, libevent) cost every start of the program
// about 2 ms of CPU; in a plugin they are loaded only when the process was started as a rank.
// Plain C types only. Each call returns MPI's error code (0 on success), as MPI itself does;
// MPI's default handler ends the job on an error anyway.

#ifdef __cplusplus
extern "C" {
#endif

// Raised whenever a function or its meaning changes; the loader refuses another version.
#define MVREID_MPI_ABI 1

int mvreid_mpi_abi(void);

// MPI_Init_thread with MPI_THREAD_FUNNELED (only the main thread calls MPI), then this rank and
// the number of ranks.
int mvreid_mpi_init(int* argc, char*** argv, int* rank, int* ranks);
int mvreid_mpi_finalize(void);
int mvreid_mpi_abort(int code);

// Bytes (MPI_BYTE) and one 64-bit integer (MPI_INT64_T), sent and received with a tag.
int mvreid_mpi_send_bytes(const void* data, int size, int destination, int tag);
int mvreid_mpi_recv_bytes(void* data, int size, int source, int tag);
int mvreid_mpi_send_int64(long long value, int destination, int tag);
int mvreid_mpi_recv_int64(long long* value, int source, int tag);

// Whether a message from any rank with any tag is waiting (MPI_Iprobe): its source, tag and
// size in bytes.
int mvreid_mpi_probe(int* pending, int* source, int* tag, int* size);

// Broadcasts from `root`: one unsigned 64-bit integer, and bytes.
int mvreid_mpi_bcast_uint64(unsigned long long* value, int root);
int mvreid_mpi_bcast_bytes(void* data, int size, int root);

#ifdef __cplusplus
}
#endif
