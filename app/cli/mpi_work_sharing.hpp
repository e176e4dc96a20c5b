#pragma once
// The CLI's work sharing (pipeline/work_sharing.hpp): the ranks of an MPI job when this process
// was started as one (mpirun, srun) and the build has MPI (MVREID_MPI), else this process alone.
// Rank 0 only coordinates: it hands out items on request, gathers the results, writes the
// outputs, draws the progress and notices Ctrl-C and failures at once; the other ranks work.

#include "pipeline/work_sharing.hpp"

namespace mvreid::cli {

// Joins the MPI job when this process is a rank of one (called once, first thing in main).
void startWorkSharing(int& argc, char**& argv);

WorkSharing& workSharing();

// Leaves the job with the command's exit code and returns it. A rank that fails once items are
// being shared ends the whole job (MPI_Abort), so no rank waits for it.
int endWorkSharing(int code);

}  // namespace mvreid::cli
