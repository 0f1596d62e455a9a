// The shared worker pool (onlooker/logic/workers.hpp): the learner's coverage tests, vision's
// frames, the recorder's frames and the benchmarks rely on each index running exactly once,
// on a worker number they can index scratch space with, and on errors coming back to the
// caller as the same error whatever the threads' timing.
#include <doctest/doctest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "onlooker/logic/workers.hpp"

using namespace onlooker::logic;

TEST_CASE("every index runs once, on a worker number below the pool's size") {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    WorkerPool pool(threads);
    CHECK(pool.size() == threads);
    for (size_t count : {size_t(0), size_t(1), size_t(2), size_t(7), size_t(1000)}) {
      std::vector<std::atomic<int>> runs(count);
      std::atomic<bool> bad_worker{false};
      std::vector<size_t> progress;
      pool.run_indices(
          count,
          [&](size_t i, unsigned w) {
            if (w >= pool.size()) bad_worker = true;
            ++runs[i];
          },
          [&](size_t done, size_t total) {
            CHECK(total == count);
            progress.push_back(done);
          });
      CHECK_FALSE(bad_worker);
      for (size_t i = 0; i < count; ++i) CHECK(runs[i] == 1);
      // Progress counts up by one to the count, one call at a time.
      REQUIRE(progress.size() == count);
      for (size_t k = 0; k < count; ++k) CHECK(progress[k] == k + 1);
    }
  }
}

TEST_CASE("per-worker scratch gives the same results for any number of threads") {
  // Each worker keeps its own accumulator, as vision keeps a frame buffer per worker; the
  // results are written by index, so they cannot depend on which worker ran what.
  auto squares = [](unsigned threads) {
    WorkerPool pool(threads);
    std::vector<std::vector<long>> scratch(pool.size());
    std::vector<long> out(500);
    pool.run_indices(out.size(), [&](size_t i, unsigned w) {
      scratch[w].assign(i + 1, static_cast<long>(i));
      long s = 0;
      for (long v : scratch[w]) s += v;
      out[i] = s;
    });
    return out;
  };
  const auto one = squares(1);
  for (size_t i = 0; i < one.size(); ++i) CHECK(one[i] == static_cast<long>(i * (i + 1)));
  CHECK(squares(2) == one);
  CHECK(squares(5) == one);
}

TEST_CASE("indices start in increasing order, so a job may wait for an earlier one") {
  // A chain: index i waits until i-1 has passed its turn on, as vision's plane prior is.
  // Were indices handed out in another order, this would deadlock or break the order.
  for (unsigned threads : {2u, 3u, 4u}) {
    WorkerPool pool(threads);
    std::mutex m;
    std::condition_variable turn;
    size_t next = 0;
    std::vector<size_t> order;
    pool.run_indices(200, [&](size_t i, unsigned) {
      std::unique_lock<std::mutex> lock(m);
      turn.wait(lock, [&] { return next == i; });
      order.push_back(i);
      ++next;
      turn.notify_all();
    });
    REQUIRE(order.size() == 200);
    for (size_t i = 0; i < order.size(); ++i) CHECK(order[i] == i);
  }
}

TEST_CASE("the error of the lowest failing index comes back, and the hand-out stops") {
  for (unsigned threads : {1u, 2u, 4u}) {
    WorkerPool pool(threads);
    std::atomic<size_t> ran{0};
    std::string what;
    try {
      pool.run_indices(10000, [&](size_t i, unsigned) {
        ++ran;
        if (i == 40 || i == 41 || i == 300) throw std::runtime_error("index " + std::to_string(i));
      });
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    CHECK(what == "index 40");
    // After the throw no new index is handed out: at most the ones already started finish.
    CHECK(ran.load() < 10000);
    // The pool still works after an error.
    std::atomic<size_t> again{0};
    pool.run_indices(100, [&](size_t, unsigned) { ++again; });
    CHECK(again == 100);
  }
}

TEST_CASE("run calls the body once per worker and rethrows the lowest worker's error") {
  WorkerPool pool(3);
  std::vector<std::atomic<int>> calls(3);
  pool.run(3, [&](unsigned w) { ++calls[w]; });
  for (auto& c : calls) CHECK(c == 1);
  // Fewer calls than workers: only workers 0..n-1 run.
  pool.run(2, [&](unsigned w) { ++calls[w]; });
  CHECK(calls[0] == 2);
  CHECK(calls[1] == 2);
  CHECK(calls[2] == 1);
  std::string what;
  try {
    pool.run(3, [&](unsigned w) {
      if (w >= 1) throw std::runtime_error("worker " + std::to_string(w));
    });
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  CHECK(what == "worker 1");
}

TEST_CASE("parallel_for with 0 threads uses the hardware's") {
  std::atomic<size_t> n{0};
  parallel_for(64, 0, [&](size_t, unsigned w) {
    CHECK(w < hardware_workers());
    ++n;
  });
  CHECK(n == 64);
  CHECK(hardware_workers() >= 1);
}
