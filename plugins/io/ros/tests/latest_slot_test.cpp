#include "latest_slot.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

using pnlidar::roslive::LatestSlot;
using namespace std::chrono_literals;

TEST(LatestSlot, KeepsOnlyTheNewestAndCountsWhatItReplaced) {
  LatestSlot<int> slot;
  EXPECT_FALSE(slot.put(1));
  EXPECT_TRUE(slot.put(2));
  EXPECT_TRUE(slot.put(3));
  EXPECT_EQ(slot.take(0ms), 3);
  EXPECT_EQ(slot.dropped(), 2u);
  EXPECT_EQ(slot.received(), 3u);
  EXPECT_FALSE(slot.take(0ms).has_value());
  EXPECT_FALSE(slot.put(4));  // the slot was empty again: nothing dropped
  EXPECT_EQ(slot.dropped(), 2u);
}

TEST(LatestSlot, TakeWaitsForAPutFromAnotherThread) {
  LatestSlot<int> slot;
  std::thread producer([&] {
    std::this_thread::sleep_for(20ms);
    slot.put(7);
  });
  EXPECT_EQ(slot.take(5s), 7);
  producer.join();
}

TEST(LatestSlot, CloseWakesAWaitingTake) {
  LatestSlot<int> slot;
  std::thread closer([&] {
    std::this_thread::sleep_for(20ms);
    slot.close();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(slot.take(30s).has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  closer.join();
}
