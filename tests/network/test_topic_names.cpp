// ROS 2 topic names on DDS (the rt/ prefix) and domain ids: what is accepted, what is refused
// with the field named.
#include <gtest/gtest.h>

#include "bioaware/core/error.hpp"
#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds.hpp"

using namespace bioaware;
using namespace bioaware::network;

TEST(TopicNames, RosTopicsGetTheRtPrefix) {
  EXPECT_EQ(ddsTopicName(kWrenchTopic, "t"), "rt/bioaware/ft/wrench");
  EXPECT_EQ(ddsTopicName("/a", "t"), "rt/a");
  EXPECT_EQ(ddsTopicName("/lab_2/ft/wrench_A", "t"), "rt/lab_2/ft/wrench_A");
  for (const char* t : {kWrenchTopic, kContactTopic, kJointStateTopic, kImpedanceTopic, kFyd2StateTopic,
                        kFyd2CommandTopic, kFyd2ReplyTopic})
    EXPECT_EQ(ddsTopicName(t, "t"), std::string("rt") + t);
}

TEST(TopicNames, BadNamesAreRefusedNamingTheField) {
  for (const char* bad : {"", "/", "bioaware/ft", "/bioaware/", "/bio//ware", "/bio ware", "/bio-ware", "/2ft",
                          "/a/3b", "/bio\xc3\xa9"}) {
    try {
      ddsTopicName(bad, "topic");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "topic");
      EXPECT_NE(std::string(e.what()).find("ROS 2 topic"), std::string::npos) << e.what();
    }
  }
}

TEST(Domains, IdsFitTheDdsiPortMapping) {
  EXPECT_EQ(checkDomain(0, "--domain"), 0);
  EXPECT_EQ(checkDomain(kMaxDomainId, "--domain"), kMaxDomainId);
  // RTPS 9.6.1.1: the discovery port 7400 + 250 d must be a port, d = 232 is the last; there the
  // unicast ports 7400 + 250 d + 11 + 2 i still fit the 21 participants of the test configuration.
  EXPECT_LE(7400 + 250 * kMaxDomainId + 11 + 2 * 20, 65535);
  EXPECT_GT(7400 + 250 * (kMaxDomainId + 1), 65535);
  EXPECT_THROW(checkDomain(-1, "--domain"), InputError);
  try {
    checkDomain(233, "--domain");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--domain");
    EXPECT_NE(std::string(e.what()).find("233"), std::string::npos);
  }
}
