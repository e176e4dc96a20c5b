#pragma once

namespace mvreid::cli {

// Lays out the process heap for a run that allocates tens of megabytes at once (the parts
// detector's responses and messages): one arena for every thread, grown in 64 MB steps and never
// trimmed (the worker threads' own arenas gave their memory back after each job, to be faulted in
// again by the next), its first step on transparent huge pages. On this kind of machine (a
// virtual machine where each page fault is a trip through the hypervisor) the faults cost
// `detect` on a 320x240 image about 120 ms of CPU, more than a third of the whole run: 14,000
// faults before, about 2,200 after. Call first thing in main.
void prepareProcessHeap();

}  // namespace mvreid::cli
