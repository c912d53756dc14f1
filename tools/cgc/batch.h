// `cgc -batch JOBS [-j N]`: many compiles in one process (batch.cpp's design note).
#pragma once

namespace cgc_cli {

// True when argv asks for batch mode (`-batch` as the first argument).
bool isBatchCommand(int argc, char** argv);

// Runs the batch that argv describes; returns the process's exit status (0: every job
// succeeded).
int runBatch(int argc, char** argv);

} // namespace cgc_cli
