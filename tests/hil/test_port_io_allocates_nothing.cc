// After open(), send and receive touch no heap: counted by the interposed allocator
// (tests/support/allocation_counter.cc) over many frames through a real socket, refused frames
// and an empty drain included.
#include <catch2/catch.hpp>

#include "tests/hil/bench_interfaces.h"
#include "tests/hil/port_helpers.h"
#include "tests/support/allocation_counter.h"

namespace flipnet::linux_port::testing {

TEST_CASE("send and receive make no heap call after open", "[faults]") {
  PortOptions receiver_options;
  receiver_options.rx_ids = {{0x123, false}, {0x1ABCDE0F, true}};
  auto sender = open_port(fd_interface(), {});
  auto receiver = open_port(fd_interface(), receiver_options);
  const can::CanFrame classic = make_frame(0x123, false, false, counting_bytes(8, 0));
  const can::CanFrame fd = make_frame(0x1ABCDE0F, true, true, counting_bytes(64, 0));
  const can::CanFrame invalid = make_frame(0x800, false, false, {1});
  ReceivedCanFrame out[16];
  size_t received = 0, sent = 0;
  flipnet::testing::AllocationCounter counter;
  for (int i = 0; i < 2000; ++i) {
    sent += sender->send(i % 2 ? classic : fd) == linux_port::CanIoStatus::kOk ? 1 : 0;
    sender->send(invalid);
    received += receiver->receive({out, 16}).frames;
  }
  const size_t allocations = counter.stop();
  received += receive_frames(*receiver, sent - received, 10000).size();
  CHECK(allocations == 0);
  CHECK(sent == 2000);
  CHECK(received == 2000);
}

}  // namespace flipnet::linux_port::testing
