% A program whose top/0 does nothing: bench_prolog --swi-bench runs it first, so that the
% table shows each system's peak memory with only the driver loaded.

top.
