// The worker pool: threads wait for a new generation of work, run it, and report back.
#include "onlooker/logic/workers.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace onlooker::logic {

struct WorkerPool::Impl {
  std::vector<std::thread> threads;
  std::mutex m;
  std::condition_variable start_cv, done_cv;
  uint64_t generation = 0;
  unsigned active = 0;   // workers 1..active-1 take part in the current generation
  unsigned pending = 0;  // of those, the ones not finished yet
  bool quit = false;
  const std::function<void(unsigned)>* body = nullptr;
  std::vector<std::exception_ptr> errors;  // by worker

  void call(unsigned w) {
    try {
      (*body)(w);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  }

  void loop(unsigned w) {
    uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(m);
        start_cv.wait(lock, [&] { return quit || generation != seen; });
        if (quit) return;
        seen = generation;
        if (w >= active) continue;
      }
      call(w);
      std::lock_guard<std::mutex> lock(m);
      if (--pending == 0) done_cv.notify_one();
    }
  }
};

WorkerPool::WorkerPool(unsigned threads) : impl_(std::make_unique<Impl>()) {
  threads = std::max(1u, threads);
  impl_->errors.resize(threads);
  for (unsigned w = 1; w < threads; ++w) impl_->threads.emplace_back([this, w] { impl_->loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(impl_->m);
    impl_->quit = true;
  }
  impl_->start_cv.notify_all();
  for (auto& t : impl_->threads) t.join();
}

unsigned WorkerPool::size() const {
  return static_cast<unsigned>(impl_->threads.size()) + 1;
}

void WorkerPool::run(unsigned n, const std::function<void(unsigned)>& body) {
  n = std::min(n, size());
  if (n == 0) return;
  if (n == 1) {
    body(0);
    return;
  }
  Impl& p = *impl_;
  std::fill(p.errors.begin(), p.errors.end(), nullptr);
  {
    std::lock_guard<std::mutex> lock(p.m);
    p.body = &body;
    p.active = n;
    p.pending = n - 1;
    ++p.generation;
  }
  p.start_cv.notify_all();
  p.call(0);
  {
    std::unique_lock<std::mutex> lock(p.m);
    p.done_cv.wait(lock, [&] { return p.pending == 0; });
    p.body = nullptr;
  }
  for (unsigned w = 0; w < n; ++w)
    if (p.errors[w]) std::rethrow_exception(p.errors[w]);
}

void WorkerPool::run_indices(size_t count, const std::function<void(size_t, unsigned)>& job,
                             const std::function<void(size_t, size_t)>& done) {
  if (count == 0) return;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;  // guards finished, the done callback and the first error
  size_t finished = 0;
  size_t error_index = count;
  std::exception_ptr error;
  run(static_cast<unsigned>(std::min<size_t>(count, size())), [&](unsigned w) {
    for (size_t i; !stop.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < count;) {
      try {
        job(i, w);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        stop = true;
        return;
      }
      std::lock_guard<std::mutex> lock(m);
      ++finished;
      if (done) done(finished, count);
    }
  });
  if (error) std::rethrow_exception(error);
}

void parallel_for(size_t count, unsigned threads, const std::function<void(size_t, unsigned)>& job,
                  const std::function<void(size_t, size_t)>& done) {
  WorkerPool pool(workers_for(threads, count));
  pool.run_indices(count, job, done);
}

unsigned hardware_workers() {
  return std::max(1u, std::thread::hardware_concurrency());
}

unsigned workers_for(unsigned threads, size_t count) {
  if (threads == 0) threads = hardware_workers();
  return static_cast<unsigned>(std::max<size_t>(1, std::min<size_t>(threads, count)));
}

}  // namespace onlooker::logic
