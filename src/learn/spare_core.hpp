// learn: the update's second pair of hands (no LibTorch here). An update whose work splits into
// two independent halves (learn::LearnerCore::fork: the policy's and the value nets' passes of a
// minibatch, the two policies' passes of CoPO's meta step) offers the second half here; a thread
// that would otherwise sit idle takes it (help()), and the updater runs it itself when nobody has.
// Which thread runs a half never changes what it computes: each half touches its own networks,
// gradients and scratch, in the same order with the same kernels, so an update is bit-identical
// however the halves were placed, and placement may follow the wall clock. Who helps (the
// trainer, learn/trainer.cpp):
//   synchronous  a helper thread of its own, blocked whenever no update runs (collection leaves
//                it idle, so the two never share a core);
//   --overlap    the collector, once its rollout is done and it would wait for the update; while
//                it collects, the updater runs both halves itself.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>

namespace starling::learn {

class SpareCore {
 public:
  SpareCore() = default;
  SpareCore(const SpareCore&) = delete;
  SpareCore& operator=(const SpareCore&) = delete;

  // Runs a on the calling thread and offers b to a helper; runs b itself after a if no helper took
  // it, else waits for the helper to finish it. An exception of either half is rethrown here (a's
  // first), after both have stopped.
  void fork(const std::function<void()>& a, const std::function<void()>& b);

  // Runs offered halves on the calling thread until close(); returns at once if closed.
  void help();
  void open();   // help() waits for work again (the trainer: before the update is submitted)
  void close();  // every help() returns (the update is done, or the trainer shuts down)

  // Halves run by a helper since construction (the tests' and the profile's count).
  std::int64_t helped() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable wake_;      // a helper: a half is on offer, or closed
  std::condition_variable finished_;  // the updater: the taken half is done
  const std::function<void()>* offered_ = nullptr;
  bool taken_ = false, done_ = false, open_ = false;
  std::exception_ptr error_;
  std::int64_t helped_ = 0;
};

}  // namespace starling::learn
