#pragma once
// A growable array that is one pointer wide: its size and capacity live in the heap block before the
// elements, so an empty list costs 8 bytes instead of std::vector's 24. Value holds three of them per node,
// and a large document holds millions of nodes, most of them with no children. The interface is the part of
// std::vector the readers use.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <utility>

namespace mend::model {

template <class T>
class CompactList {
 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  CompactList() = default;
  CompactList(const CompactList& other) {
    reserve(other.size());
    for (const T& item : other) push_back(item);
  }
  CompactList(CompactList&& other) noexcept : block_(std::exchange(other.block_, nullptr)) {}
  CompactList& operator=(const CompactList& other) {
    if (this != &other) {
      CompactList copy(other);
      swap(copy);
    }
    return *this;
  }
  CompactList& operator=(CompactList&& other) noexcept {
    CompactList taken(std::move(other));
    swap(taken);
    return *this;
  }
  ~CompactList() { release(); }

  void swap(CompactList& other) noexcept { std::swap(block_, other.block_); }

  [[nodiscard]] std::size_t size() const { return block_ ? block_->size : 0; }
  [[nodiscard]] std::size_t capacity() const { return block_ ? block_->capacity : 0; }
  [[nodiscard]] bool empty() const { return size() == 0; }

  T* begin() { return data(); }
  T* end() { return data() + size(); }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size(); }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }
  T& at(std::size_t i) { return i < size() ? data()[i] : throw std::out_of_range("CompactList::at"); }
  const T& at(std::size_t i) const { return i < size() ? data()[i] : throw std::out_of_range("CompactList::at"); }
  T& front() { return data()[0]; }
  const T& front() const { return data()[0]; }
  T& back() { return data()[size() - 1]; }
  const T& back() const { return data()[size() - 1]; }

  template <class... Args>
  T& emplace_back(Args&&... args) {
    if (size() == capacity()) grow(std::max<std::size_t>(4, capacity() * 2));
    T* slot = new (data() + block_->size) T(std::forward<Args>(args)...);
    ++block_->size;
    return *slot;
  }
  void push_back(const T& item) { emplace_back(item); }
  void push_back(T&& item) { emplace_back(std::move(item)); }

  void reserve(std::size_t n) {
    if (n > capacity()) grow(n);
  }
  void shrink_to_fit() {
    if (size() == 0) release();
    else if (size() < capacity()) grow(size());
  }
  void clear() {
    for (T& item : *this) item.~T();
    if (block_) block_->size = 0;
  }

 private:
  struct alignas(T) alignas(std::uint64_t) Block {
    std::uint32_t size;
    std::uint32_t capacity;
  };
  // A function, not a constant, so that the list may be a member of its own element type (as in Value).
  static constexpr std::size_t header() { return (sizeof(Block) + alignof(T) - 1) / alignof(T) * alignof(T); }

  T* data() const {
    return block_ ? std::launder(reinterpret_cast<T*>(reinterpret_cast<char*>(block_) + header())) : nullptr;
  }
  // Moves the elements into a block of exactly `n` places (n >= size()).
  void grow(std::size_t n) {
    if (n > UINT32_MAX) throw std::length_error("CompactList: more than 4 billion elements");
    void* raw = ::operator new(header() + n * sizeof(T), std::align_val_t(alignof(Block)));
    auto* fresh = new (raw) Block{0, static_cast<std::uint32_t>(n)};
    T* to = reinterpret_cast<T*>(static_cast<char*>(raw) + header());
    for (T& item : *this) {
      new (to + fresh->size) T(std::move(item));
      ++fresh->size;
    }
    release();
    block_ = fresh;
  }
  void release() {
    if (!block_) return;
    clear();
    block_->~Block();
    ::operator delete(block_, std::align_val_t(alignof(Block)));
    block_ = nullptr;
  }

  Block* block_ = nullptr;
};

}  // namespace mend::model
