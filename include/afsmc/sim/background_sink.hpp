#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "afsmc/sim/row_sink.hpp"

namespace afsmc::sim {

//! Hands the rows of a run to another sink on a thread of its own, so that what that sink does
//! with them (formatting numbers, writing a file) overlaps the simulation instead of following it.
//! row() copies the values into a ring of `capacity` rows preallocated at header() (no
//! allocation, no lock: one producer, one consumer, two atomic indices) and returns; the worker
//! passes them on in order, woken once per batch of capacity/8 rows. When the ring is full, row()
//! waits for the worker — memory stays bounded whatever the run's length. finish() waits until
//! every row has been passed on and stops the worker (the destructor does too). The wrapped sink's
//! header() runs on the caller's thread, its row() on the worker's; it must outlive this object.
class BackgroundSink final : public RowSink {
 public:
  explicit BackgroundSink(RowSink& sink, std::size_t capacity = 256)
      : sink_(sink),
        capacity_(std::max<std::size_t>(capacity, 2)),
        batch_(std::max<std::size_t>(capacity_ / 8, 1)) {}
  BackgroundSink(const BackgroundSink&) = delete;
  BackgroundSink& operator=(const BackgroundSink&) = delete;
  BackgroundSink(BackgroundSink&&) = delete;
  BackgroundSink& operator=(BackgroundSink&&) = delete;
  ~BackgroundSink() override { finish(); }

  void header(std::span<const std::string> names) override {
    finish();
    sink_.header(names);
    width_ = names.size();
    ring_.assign(capacity_ * width_, 0.0);
    head_.store(0);
    tail_.store(0);
    done_.store(false);
    worker_ = std::thread([this] { drain(); });
  }

  void row(std::span<const double> values) noexcept override {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    // Full: wait for the worker to take a row.
    for (std::uint64_t tail = tail_.load(std::memory_order_acquire); head - tail >= capacity_;
         tail = tail_.load(std::memory_order_acquire))
      tail_.wait(tail, std::memory_order_acquire);
    std::copy_n(values.begin(), std::min(values.size(), width_),
                ring_.begin() + static_cast<std::ptrdiff_t>((head % capacity_) * width_));
    head_.store(head + 1, std::memory_order_release);
    // Wake the worker once per batch, not per row: a wake is a system call that costs more than
    // the row. A sleeping worker has left tail = head at some h0; by the time the ring is full,
    // head has passed a multiple of the batch since h0 (capacity ≥ batch), so it has been woken.
    if ((head + 1) % batch_ == 0) {
      signal_.fetch_add(1, std::memory_order_release);
      signal_.notify_one();
    }
  }

  //! Waits until the wrapped sink has every row, then stops the worker. Idempotent.
  void finish() noexcept {
    if (!worker_.joinable()) return;
    done_.store(true, std::memory_order_release);
    signal_.fetch_add(1, std::memory_order_release);
    signal_.notify_one();
    worker_.join();
  }

 private:
  void drain() noexcept {
    std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    for (;;) {
      const std::uint32_t seen = signal_.load(std::memory_order_acquire);
      const std::uint64_t head = head_.load(std::memory_order_acquire);
      if (head == tail) {
        if (done_.load(std::memory_order_acquire)) {
          if (head_.load(std::memory_order_acquire) == tail) return;
          continue;
        }
        signal_.wait(seen, std::memory_order_acquire);  // until row() or finish() signals
        continue;
      }
      for (; tail != head; ++tail) {
        sink_.row({ring_.data() + (tail % capacity_) * width_, width_});
        tail_.store(tail + 1, std::memory_order_release);
        if ((tail + 1) % batch_ == 0) tail_.notify_one();  // a producer waiting on a full ring
      }
      tail_.notify_one();
    }
  }

  RowSink& sink_;
  std::size_t capacity_;
  std::size_t batch_;  // rows between two wake-ups of the worker (and of a waiting producer)
  std::size_t width_ = 0;
  std::vector<double> ring_;
  std::atomic<std::uint64_t> head_{0};    // rows written by row()
  std::atomic<std::uint64_t> tail_{0};    // rows passed on by the worker
  std::atomic<std::uint32_t> signal_{0};  // bumped by every row() and by finish()
  std::atomic<bool> done_{false};
  std::thread worker_;
};

}  // namespace afsmc::sim
