#include "vicon_bridge/udp_receiver.h"


#include <gtest/gtest.h>

#include "common/clock.h"
#include "common/test_util.h"
#include "vicon_bridge/test_udp.h"

namespace swarm::vicon {
namespace {

using common::testing::WhatOf;
using testing::SendToLoopback;


TEST(UdpReceiver, ReceivesWithKernelTimestamp) {
  UdpReceiverOptions options;
  options.bind_address = "127.0.0.1";
  options.port = 0;
  UdpReceiver rx(options);
  ASSERT_GT(rx.port(), 0);
  const int64_t before = common::RealtimeNowNs();
  ASSERT_TRUE(SendToLoopback(rx.port(), {1, 2, 3, 4, 5, 6}));
  std::vector<uint8_t> got;
  int64_t recv_ns = 0;
  ASSERT_TRUE(rx.Receive(got, recv_ns, 2000));
  EXPECT_EQ(got, (std::vector<uint8_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_GE(recv_ns, before);
  EXPECT_LE(recv_ns, common::RealtimeNowNs());
}

TEST(UdpReceiver, EmptyDatagramAndTimeout) {
  UdpReceiverOptions options;
  options.bind_address = "127.0.0.1";
  options.port = 0;
  UdpReceiver rx(options);
  std::vector<uint8_t> got{9};
  int64_t recv_ns = 0;
  EXPECT_FALSE(rx.Receive(got, recv_ns, 10));
  ASSERT_TRUE(SendToLoopback(rx.port(), {}));
  ASSERT_TRUE(rx.Receive(got, recv_ns, 2000));
  EXPECT_TRUE(got.empty());
}

TEST(UdpReceiver, BadOptionsNameTheFlag) {
  UdpReceiverOptions options;
  options.bind_address = "not-an-ip";
  EXPECT_NE(WhatOf<std::invalid_argument>([&] { UdpReceiver rx(options); }).find("--bind"), std::string::npos);
  options.bind_address = "0.0.0.0";
  options.port = 70000;
  EXPECT_THROW(UdpReceiver rx(options), std::invalid_argument);
}

TEST(UdpReceiver, PortInUseIsARuntimeError) {
  UdpReceiverOptions options;
  options.bind_address = "127.0.0.1";
  options.port = 0;
  UdpReceiver first(options);
  options.port = first.port();
  EXPECT_THROW(UdpReceiver second(options), std::runtime_error);
}

}  // namespace
}  // namespace swarm::vicon
