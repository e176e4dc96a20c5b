// libmvreid_mpi.so: MPI behind the C interface of cli/mpi_abi.h, loaded by
// cli/mpi_work_sharing.cpp when the process was started as a rank of an MPI job.

#define OMPI_SKIP_MPICXX 1  // the C interface only (Open MPI's mpi.h would bring its C++ bindings)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdint>

#include "cli/mpi_abi.h"

#define MVREID_EXPORT __attribute__((visibility("default")))

extern "C" {

MVREID_EXPORT int mvreid_mpi_abi(void) { return MVREID_MPI_ABI; }

MVREID_EXPORT int mvreid_mpi_init(int* argc, char*** argv, int* rank, int* ranks) {
  int provided = 0;
  int rc = MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  if (rc == MPI_SUCCESS) rc = MPI_Comm_rank(MPI_COMM_WORLD, rank);
  if (rc == MPI_SUCCESS) rc = MPI_Comm_size(MPI_COMM_WORLD, ranks);
  return rc;
}

MVREID_EXPORT int mvreid_mpi_finalize(void) { return MPI_Finalize(); }

MVREID_EXPORT int mvreid_mpi_abort(int code) { return MPI_Abort(MPI_COMM_WORLD, code); }

MVREID_EXPORT int mvreid_mpi_send_bytes(const void* data, int size, int destination, int tag) {
  return MPI_Send(data, size, MPI_BYTE, destination, tag, MPI_COMM_WORLD);
}

MVREID_EXPORT int mvreid_mpi_recv_bytes(void* data, int size, int source, int tag) {
  return MPI_Recv(data, size, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

MVREID_EXPORT int mvreid_mpi_send_int64(long long value, int destination, int tag) {
  const std::int64_t v = value;
  return MPI_Send(&v, 1, MPI_INT64_T, destination, tag, MPI_COMM_WORLD);
}

MVREID_EXPORT int mvreid_mpi_recv_int64(long long* value, int source, int tag) {
  std::int64_t v = -1;
  const int rc = MPI_Recv(&v, 1, MPI_INT64_T, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  *value = v;
  return rc;
}

MVREID_EXPORT int mvreid_mpi_probe(int* pending, int* source, int* tag, int* size) {
  MPI_Status status;
  int rc = MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, pending, &status);
  if (rc != MPI_SUCCESS || !*pending) return rc;
  *source = status.MPI_SOURCE;
  *tag = status.MPI_TAG;
  return MPI_Get_count(&status, MPI_BYTE, size);
}

MVREID_EXPORT int mvreid_mpi_bcast_uint64(unsigned long long* value, int root) {
  std::uint64_t v = *value;
  const int rc = MPI_Bcast(&v, 1, MPI_UINT64_T, root, MPI_COMM_WORLD);
  *value = v;
  return rc;
}

MVREID_EXPORT int mvreid_mpi_bcast_bytes(void* data, int size, int root) {
  return MPI_Bcast(data, size, MPI_BYTE, root, MPI_COMM_WORLD);
}

}  // extern "C"
