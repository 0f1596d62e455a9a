// Standard output for `ilp`: buffered in one place so that a signal handler can write out
// what is pending. Line-buffered when standard output is a terminal, block-buffered
// otherwise; SIGINT and SIGTERM flush it before the process dies of the signal.
#pragma once

/// Routes std::cout through the flushable buffer and installs the signal handlers.
void install_output_buffer();
/// Flushes std::cout and puts its original buffer back (call before returning from main).
void finish_output_buffer();
