// Keeps the active model's swap apart from uploads that score with it: an upload takes the
// model, predicts and stores its segments inside one pass; a swap waits until no pass is open
// and holds new ones back until it has re-scored what is stored and installed the new model.
// Without it, an upload that took the old model before the swap could store its old scores
// after the swap had re-scored the store, and keep them.
#pragma once

#include <condition_variable>
#include <mutex>

namespace affmap {

/// Uploads pass through in any number at once; a swap has the gate to itself. A waiting swap
/// goes before uploads that arrive after it, so a stream of uploads cannot hold it off.
class ModelSwapGate {
 public:
  /// An open upload pass; closes when destroyed.
  class UploadPass {
   public:
    explicit UploadPass(ModelSwapGate& gate) : gate_(&gate) { gate_->EnterUpload(); }
    UploadPass(const UploadPass&) = delete;
    UploadPass& operator=(const UploadPass&) = delete;
    ~UploadPass() { gate_->LeaveUpload(); }

   private:
    ModelSwapGate* gate_;
  };

  /// The gate held by a swap; released when destroyed.
  class Swap {
   public:
    explicit Swap(ModelSwapGate& gate) : gate_(&gate) { gate_->BeginSwap(); }
    Swap(const Swap&) = delete;
    Swap& operator=(const Swap&) = delete;
    ~Swap() { gate_->EndSwap(); }

   private:
    ModelSwapGate* gate_;
  };

  /// True while a swap waits for the gate or holds it.
  bool SwapPending() {
    std::lock_guard lock(mutex_);
    return swaps_waiting_ > 0 || swapping_;
  }

 private:
  void EnterUpload() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return swaps_waiting_ == 0 && !swapping_; });
    ++open_uploads_;
  }
  void LeaveUpload() {
    std::lock_guard lock(mutex_);
    if (--open_uploads_ == 0) changed_.notify_all();
  }
  void BeginSwap() {
    std::unique_lock lock(mutex_);
    ++swaps_waiting_;
    changed_.wait(lock, [this] { return open_uploads_ == 0 && !swapping_; });
    --swaps_waiting_;
    swapping_ = true;
  }
  void EndSwap() {
    std::lock_guard lock(mutex_);
    swapping_ = false;
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  int open_uploads_ = 0;
  int swaps_waiting_ = 0;
  bool swapping_ = false;
};

}  // namespace affmap
