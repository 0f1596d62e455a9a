// The one worker pool of the project: the learner's coverage tests, vision's frames, the
// recorder's frames and the benchmarks' configurations all run on it. The calling thread is
// one of the workers, so a pool of one thread starts none and runs everything in order.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace onlooker::logic {

/// A fixed set of threads, started once and reused by every run (the learner calls run()
/// thousands of times a second, so no run starts a thread).
///
/// Runs never overlap: run(), run_indices() and the pool's destructor must be called from
/// one thread at a time (the thread that owns the pool).
class WorkerPool {
 public:
  /// A pool of `threads` workers (at least 1): the calling thread and `threads - 1` others.
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// The number of workers, the calling thread included.
  unsigned size() const;

  /// Runs body(w) once for each worker w in [0, min(n, size())), w = 0 on the calling thread,
  /// and returns when every call has returned. If calls throw, the exception of the lowest
  /// w is rethrown (after all have returned), so which error is reported does not depend on
  /// the threads' timing.
  void run(unsigned n, const std::function<void(unsigned worker)>& body);

  /// Runs job(i, w) for every index i in [0, count) once, on whichever worker w is free.
  /// Indices are handed out in increasing order, so when job(i, ...) starts, every index
  /// below i has started: a job may wait for an earlier index's result (a chain over the
  /// frames) without a deadlock. `done(k, count)`, if given, is called after each finished
  /// index with the number finished so far, one call at a time. The first job that throws
  /// stops the hand-out of further indices; once the running ones have returned, the
  /// exception of the lowest index that threw is rethrown.
  void run_indices(size_t count, const std::function<void(size_t index, unsigned worker)>& job,
                   const std::function<void(size_t done, size_t count)>& done = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A pool for one loop: WorkerPool(min(threads, count)).run_indices(count, job, done).
/// `threads` 0 means one per hardware thread.
void parallel_for(size_t count, unsigned threads,
                  const std::function<void(size_t index, unsigned worker)>& job,
                  const std::function<void(size_t done, size_t count)>& done = {});

/// The number of workers a `--threads 0` or `-j 0` means: the hardware threads, at least 1.
unsigned hardware_workers();

/// The workers worth starting for `count` items with `threads` asked for (0: the hardware's):
/// no more than there are items, and at least 1.
unsigned workers_for(unsigned threads, size_t count);

}  // namespace onlooker::logic
