#pragma once

namespace mvreid::cli {

// Lays out the process heap for a short run that allocates tens of megabytes at once (the
// parts detector's responses and messages): one arena, grown in 64 MB steps and never trimmed,
// its first step on transparent huge pages. On this kind of machine (a virtual machine where
// each page fault is a trip through the hypervisor) the first touch of 4 kB pages cost `detect`
// on a 320x240 image about 130 ms of CPU, more than a third of the whole run; 2 MB pages cut the
// faults from 14,000 to under 2,000. Call first thing in main.
void prepareProcessHeap();

}  // namespace mvreid::cli
