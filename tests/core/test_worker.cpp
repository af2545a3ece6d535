// ctest-labels: threads
// The kept second thread (core/detail/worker.hpp): jobs run one at a time, in the order they
// were handed over, even when one is handed over while another runs (the TSan preset runs this
// file).
#include "core/detail/worker.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

namespace strm::core::detail {
namespace {

TEST(Worker, AJobHandedOverWhileAnotherRunsRunsAfterIt) {
  Worker worker;
  std::promise<void> open;
  const std::shared_future<void> gate = open.get_future().share();
  int order = 0, first = 0, second = 0;  // written by the worker only, read after wait()
  worker.run([&] {
    gate.wait();
    first = ++order;
  });
  // Opens the first job's gate a while after the second run() call has started. The pause only
  // makes the hand-over during the first job certain; the result does not depend on it.
  std::thread opener([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    open.set_value();
  });
  worker.run([&] { second = ++order; });  // waits for the first job to finish
  worker.wait();
  opener.join();
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 2) << "the second job ran, after the first";
}

TEST(Worker, RunsManyJobsInTurn) {
  Worker worker;
  int sum = 0;
  for (int i = 1; i <= 100; ++i) worker.run([&sum, i] { sum += i; });
  worker.wait();
  EXPECT_EQ(sum, 5050);
}

}  // namespace
}  // namespace strm::core::detail
