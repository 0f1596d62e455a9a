// A work stack whose storage is reused from one walk to the next on the same thread.
#pragma once

#include <cstddef>
#include <vector>

namespace onlooker::logic::engine {

/// The explicit stack of an iterative term walk (storing a clause, checking a body) that
/// runs once per call of a builtin: it takes the storage the last walk of its kind on this
/// thread gave back, so a loop of small walks allocates nothing. A walk nested in another,
/// or one on another thread, starts empty. Storage grown past kKeep elements is freed
/// when the walk ends (by return or by exception), so one huge term does not pin memory.
template <typename T>
class ReusedStack {
 public:
  static constexpr size_t kKeep = 4096;
  ReusedStack() {
    items_.swap(spare());
    items_.clear();
  }
  ~ReusedStack() {
    if (items_.capacity() <= kKeep) spare().swap(items_);
  }
  ReusedStack(const ReusedStack&) = delete;
  ReusedStack& operator=(const ReusedStack&) = delete;

  std::vector<T>& operator*() { return items_; }
  std::vector<T>* operator->() { return &items_; }

 private:
  static std::vector<T>& spare() {
    thread_local std::vector<T> kept;
    return kept;
  }
  std::vector<T> items_;
};

}  // namespace onlooker::logic::engine
