// learn: the update's second pair of hands (learn/spare_core.hpp).
#include "learn/spare_core.hpp"

namespace starling::learn {

void SpareCore::fork(const std::function<void()>& a, const std::function<void()>& b) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    offered_ = &b;
    taken_ = done_ = false;
    error_ = nullptr;
  }
  wake_.notify_one();
  std::exception_ptr error_a;
  try {
    a();
  } catch (...) {
    error_a = std::current_exception();
  }
  bool mine = false;
  std::exception_ptr error_b;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!taken_) {
      offered_ = nullptr;  // withdrawn: nobody took it
      mine = true;
    } else {
      finished_.wait(lock, [this] { return done_; });
      error_b = error_;
    }
  }
  if (error_a) std::rethrow_exception(error_a);
  if (mine) b();
  if (error_b) std::rethrow_exception(error_b);
}

void SpareCore::help() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return !open_ || (offered_ && !taken_); });
    if (!(offered_ && !taken_)) return;  // closed
    taken_ = true;
    const std::function<void()>* task = offered_;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*task)();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    error_ = error;
    offered_ = nullptr;
    done_ = true;
    ++helped_;
    finished_.notify_one();
  }
}

void SpareCore::open() {
  const std::lock_guard<std::mutex> lock(mutex_);
  open_ = true;
}

void SpareCore::close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    open_ = false;
  }
  wake_.notify_all();
}

std::int64_t SpareCore::helped() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return helped_;
}

}  // namespace starling::learn
