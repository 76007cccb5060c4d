// Every key counts: the times the window gives queued X key presses before
// GLFW reads them (app/view/x11_key_times.hpp). GLFW 3.3 drops a press not later than the last
// press of its key, so each key's times must strictly increase, in the queue's order, and a
// press the server stamped later keeps its own time.
#include "x11_key_times.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace shadestep::view {
namespace {

TEST(KeyPressTimes, PressesOfOneKeyInOneMillisecondGetTimesOfTheirOwnInOrder) {
    KeyPressTimes t;
    std::vector<std::uint32_t> got;
    for (int i = 0; i < 5; ++i) got.push_back(t.separate(114, 1000));  // 114: Right
    EXPECT_EQ(got, (std::vector<std::uint32_t>{1000, 1001, 1002, 1003, 1004}));
    // The next burst, stamped 1002 by the server, follows the last time given.
    EXPECT_EQ(t.separate(114, 1002), 1005u);
    // Later than every given time: its own.
    EXPECT_EQ(t.separate(114, 2000), 2000u);
}

TEST(KeyPressTimes, EachKeyHasItsOwnClock) {
    KeyPressTimes t;
    EXPECT_EQ(t.separate(114, 500), 500u);
    EXPECT_EQ(t.separate(113, 500), 500u);  // Left at the same time as Right: both kept
    EXPECT_EQ(t.separate(114, 500), 501u);
    EXPECT_EQ(t.separate(113, 499), 501u);  // never earlier than that key's last
}

TEST(KeyPressTimes, TheServersClockWrapsAround) {
    KeyPressTimes t;
    EXPECT_EQ(t.separate(36, 0xFFFFFFFEu), 0xFFFFFFFEu);
    EXPECT_EQ(t.separate(36, 0xFFFFFFFEu), 0xFFFFFFFFu);
    EXPECT_EQ(t.separate(36, 0xFFFFFFFFu), 1u) << "0 means 'no press yet' to GLFW";
    EXPECT_EQ(t.separate(36, 5), 5u) << "after the wrap, a later time is its own";
    EXPECT_EQ(t.separate(300, 7), 7u) << "a keycode outside X's range is left as it is";
}

}  // namespace
}  // namespace shadestep::view
