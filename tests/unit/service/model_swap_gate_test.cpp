#include "service/model_swap_gate.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

namespace affmap {
namespace {

using namespace std::chrono_literals;

// A swap waits for the open upload pass; an upload arriving while the swap waits goes after it.
TEST(ModelSwapGate, ASwapWaitsForOpenUploadsAndGoesBeforeNewOnes) {
  ModelSwapGate gate;
  std::atomic<int> step{0};
  std::optional<ModelSwapGate::UploadPass> open_upload(std::in_place, gate);
  std::thread swapper([&] {
    ModelSwapGate::Swap swap(gate);
    EXPECT_EQ(step.load(), 1) << "the swap ran while an upload was open";
    std::this_thread::sleep_for(20ms);
    step = 2;
  });
  while (!gate.SwapPending()) std::this_thread::sleep_for(1ms);
  std::thread late_upload([&] {
    ModelSwapGate::UploadPass pass(gate);
    EXPECT_EQ(step.load(), 2) << "an upload passed a waiting swap";
  });
  std::this_thread::sleep_for(20ms);  // time for a wrong gate to let either through
  EXPECT_EQ(step.load(), 0);
  step = 1;
  open_upload.reset();
  swapper.join();
  late_upload.join();
}

// Uploads pass side by side.
TEST(ModelSwapGate, UploadsPassTogether) {
  ModelSwapGate gate;
  ModelSwapGate::UploadPass first(gate);
  std::atomic<bool> second_passed{false};
  std::thread other([&] {
    ModelSwapGate::UploadPass second(gate);
    second_passed = true;
  });
  other.join();
  EXPECT_TRUE(second_passed.load());
}

}  // namespace
}  // namespace affmap
