// The DDS tests' environment: the loopback-only Cyclone configuration of the repository and a
// discovery tag unique to this process, set before the first participant; a domain id per test.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace bioaware::test {

/// Domain ids of the GoogleTest DDS tests, one each, so that the tests ctest runs in parallel
/// never see each other (tests/network/test_bridge.py uses 60..89, the bench 100).
enum DdsDomain : int {
  kDomainRoundTrip = 11,
  kDomainQos = 12,
  kDomainWireBytes = 13,
  kDomainArrays = 14,
  kDomainContact = 15,
  kDomainContactNoData = 16,
  kDomainContactBadInput = 17,
  kDomainReliable = 18,
};

/// CYCLONEDDS_URI -> tests/network/cyclonedds-loopback.xml (lo only, no multicast, unicast
/// discovery to 127.0.0.1) and BIOAWARE_DDS_TAG -> this process: call before any participant.
inline void useLoopbackDds() {
  static const bool once = [] {
    const std::string uri = "file://" + std::string(BIOAWARE_SOURCE_DIR) + "/tests/network/cyclonedds-loopback.xml";
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
    setenv("BIOAWARE_DDS_TAG", ("gtest-" + std::to_string(getpid())).c_str(), 1);
    return true;
  }();
  (void)once;
}

}  // namespace bioaware::test
