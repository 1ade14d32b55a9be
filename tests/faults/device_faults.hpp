// The Net F/T client against the fake server, the FYD-2 serial driver against the simulated
// board and the qb driver against the qbmove's firmware simulator, through each fault kind as
// those links see it: every call bounded in time, a clear status during the fault, and data
// again after it (reconnecting if needed).
#pragma once

#include <string>
#include <vector>

#include "outcome.hpp"

namespace bioaware::faults {

/// One link run: what the client reported, in order (consecutive repeats collapsed).
struct LinkRun {
  std::vector<std::string> statuses;  ///< e.g. {"ok", "timeout", "ok"}
  double longest_call_s = 0.0;        ///< the slowest single read/transaction
  double call_bound_s = 0.0;          ///< what the configuration allows for one call
  bool recovered = false;             ///< valid data again after the fault
  bool data_correct = true;           ///< every delivered record is the source's (Net F/T)
  std::string counters;               ///< the client's counters in words
};

/// The Net F/T faults: drop every 3rd packet, a repeated packet, junk datagrams before every
/// 5th packet (every other one record-sized with a random sequence number), a malformed
/// packet, a 0.3 s stall, the server gone and back on the same port, the sequence number
/// 5000 backwards (a reboot).
LinkRun runNetFtUnderFault(FaultKind kind);

/// The FYD-2 board faults: 3 silent replies, a stale reply first, 40 garbage bytes before
/// each reply, 2 corrupted checksums, a reply later than the timeout, a hangup (then the
/// driver reopens a new port). The board protocol has no time stamps: ClockJump is not run.
LinkRun runSerialUnderFault(FaultKind kind);

/// The qbrobotics link (the qb driver against the firmware simulator of a qbmove on a pty):
/// 2 dropped request frames, 40 garbage bytes before each reply, 2 replies with a corrupted
/// checksum, a device that stops answering for 3 requests, a hangup (then the driver opens the
/// new port). The protocol has no stale replies to other commands nor time stamps: Freeze and
/// ClockJump are not run.
LinkRun runQbUnderFault(FaultKind kind);

std::vector<FaultOutcome> deviceFaultMatrix();

}  // namespace bioaware::faults
