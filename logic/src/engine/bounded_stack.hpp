// Growable arrays whose memory counts against the engine's memory limit.
//
// The machine's frames, choicepoints, trail, saved arguments and findall collectors live in
// BoundedStacks. Each one's whole capacity (the bytes reserved, not the elements in use)
// is counted in a MemoryBudget shared with the heap, and growth is refused before it
// happens: a stack may grow only by the room the cap leaves beside the heap in use and the
// other stacks. Large blocks (1 MiB and more) are mapped pages that grow with mremap, so
// growing never holds the old block and the new one at once (no copy, no transient peak).
//
// The growth rule: double the capacity (at least what is needed); when doubling would pass
// the cap, grow to exactly what the cap leaves; when not even what is needed fits, first
// give back what every stack holds beyond its size (and the heap's pages above its top),
// then refuse: resource_error(memory). The check runs only when a stack is full (the slow
// path); a push is one comparison, as std::vector's.
#pragma once

#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace onlooker::logic::engine {

class Machine;

/// What a machine's stacks hold, in bytes of capacity; `m` decides what they may add.
struct MemoryBudget {
  Machine* m = nullptr;
  size_t reserved = 0;
};

/// One stack's storage: malloc'd below kMapBytes, mapped pages from there on.
struct StackBlock {
  void* data = nullptr;
  size_t bytes = 0;
  MemoryBudget* budget = nullptr;
};

/// Grows `blk` (whose first `used` bytes are kept) to hold at least `need` bytes, under the
/// rule above; raises resource_error(memory) (a PrologThrow) when it may not.
void stack_grow(StackBlock& blk, size_t used, size_t need, size_t elem);
/// Gives back the capacity beyond `used` bytes (kept: at least a small block).
void stack_shrink(StackBlock& blk, size_t used, size_t elem, bool all);
void stack_release(StackBlock& blk);

template <typename T>
class BoundedStack {
  static_assert(std::is_trivially_copyable_v<T>, "elements are moved as bytes");

 public:
  BoundedStack() = default;
  explicit BoundedStack(MemoryBudget* budget) { blk_.budget = budget; }
  BoundedStack(const BoundedStack&) = delete;
  BoundedStack& operator=(const BoundedStack&) = delete;
  BoundedStack(BoundedStack&& o) noexcept : blk_(o.blk_), e_(o.e_), c_(o.c_) {
    o.blk_.data = nullptr;
    o.blk_.bytes = 0;
    o.e_ = o.c_ = nullptr;
  }
  BoundedStack& operator=(BoundedStack&& o) noexcept {
    if (this != &o) {
      stack_release(blk_);
      blk_ = o.blk_;
      e_ = o.e_;
      c_ = o.c_;
      o.blk_.data = nullptr;
      o.blk_.bytes = 0;
      o.e_ = o.c_ = nullptr;
    }
    return *this;
  }
  ~BoundedStack() { stack_release(blk_); }

  T* data() { return static_cast<T*>(blk_.data); }
  const T* data() const { return static_cast<const T*>(blk_.data); }
  T* begin() { return data(); }
  T* end() { return e_; }
  const T* begin() const { return data(); }
  const T* end() const { return e_; }
  size_t size() const { return static_cast<size_t>(e_ - data()); }
  size_t capacity() const { return static_cast<size_t>(c_ - data()); }
  /// Bytes reserved (what the budget counts for this stack).
  size_t reserved_bytes() const { return blk_.bytes; }
  bool empty() const { return e_ == data(); }
  T& operator[](size_t i) { return data()[i]; }
  const T& operator[](size_t i) const { return data()[i]; }
  T& back() { return e_[-1]; }
  const T& back() const { return e_[-1]; }

  void push_back(T v) {  // by value: `v` may be an element of this stack
    if (e_ == c_) [[unlikely]]
      grow(1);
    *e_++ = v;
  }
  template <typename... A>
  T& emplace_back(A&&... a) {
    if (e_ == c_) [[unlikely]]
      grow(1);
    T* p = ::new (static_cast<void*>(e_)) T(std::forward<A>(a)...);
    ++e_;
    return *p;
  }
  void pop_back() { --e_; }
  bool full() const { return e_ == c_; }
  /// push_back when not full().
  void push_unchecked(T v) { *e_++ = v; }
  /// Appends n elements (not from this stack).
  void append(const T* p, size_t n) {
    if (static_cast<size_t>(c_ - e_) < n) [[unlikely]]
      grow(n);
    if (n) std::memcpy(static_cast<void*>(e_), p, n * sizeof(T));
    e_ += n;
  }
  void resize(size_t n) {
    size_t s = size();
    if (n <= s) {
      e_ = data() + n;
      return;
    }
    if (n > capacity()) grow(n - s);
    for (T* p = e_; p != data() + n; ++p) ::new (static_cast<void*>(p)) T();
    e_ = data() + n;
  }
  void reserve(size_t n) {
    if (n > capacity()) grow(n - size());
  }
  void clear() { e_ = data(); }
  /// Gives back the capacity beyond the size (`all`), or beyond twice the size when the
  /// stack is less than a quarter full.
  void shrink(bool all) {
    size_t n = size();
    stack_shrink(blk_, n * sizeof(T), sizeof(T), all);
    e_ = data() + n;
    c_ = data() + blk_.bytes / sizeof(T);
  }

 private:
  [[gnu::noinline, gnu::cold]] void grow(size_t extra) {
    size_t n = size();
    // (Growth may shrink this very stack first, through the budget: read it again after.)
    stack_grow(blk_, n * sizeof(T), (n + extra) * sizeof(T), sizeof(T));
    e_ = data() + n;
    c_ = data() + blk_.bytes / sizeof(T);
  }
  StackBlock blk_;
  T* e_ = nullptr;
  T* c_ = nullptr;
};

}  // namespace onlooker::logic::engine
