// mvreid: the command-line tool (app/cli/command_line.cpp and the subcommands of app/cli/).

#include "cli/command.hpp"
#include "cli/mpi_work_sharing.hpp"
#include "cli/process_heap.hpp"

int main(int argc, char** argv) {
  mvreid::cli::prepareProcessHeap();
  mvreid::cli::startWorkSharing(argc, argv);
  return mvreid::cli::endWorkSharing(mvreid::cli::runCommandLine(argc, argv));
}
