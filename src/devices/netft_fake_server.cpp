// The fake Net F/T: one thread, one UDP socket on loopback, bounded lifetime.
#include "bioaware/devices/netft_fake_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace bioaware::devices {

FakeNetFtServer::FakeNetFtServer(Source source, double cpf, double cpt, FakeNetFtFaults faults, int per_packet,
                                 double period_s, double lifetime_s, std::uint16_t port)
    : source_(std::move(source)), cpf_(cpf), cpt_(cpt), faults_(faults),
      per_packet_(std::max(1, std::min(per_packet, kRdtMaxRecordsPerPacket))), period_s_(period_s),
      lifetime_s_(lifetime_s) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(port);
  socklen_t len = sizeof addr;
  if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    if (fd_ >= 0) ::close(fd_);
    throw std::runtime_error("FakeNetFtServer: cannot bind a loopback UDP socket");
  }
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { serve(); });
}

FakeNetFtServer::~FakeNetFtServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  ::close(fd_);
}

std::vector<std::uint16_t> FakeNetFtServer::commands() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return commands_;
}

void FakeNetFtServer::serve() {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(lifetime_s_);
  sockaddr_in client{};
  socklen_t clientLen = 0;
  bool streaming = false, buffered = false;
  std::uint32_t remaining = 0;  // records left (0 = unbounded)
  bool bounded = false;
  std::uint32_t rdtSeq = 0, ftSeq = 0;
  int packetIndex = 0;
  Eigen::Matrix<double, 6, 1> bias = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<std::uint8_t> held;  // a packet held back for a swap
  std::uint64_t junkState = 0x2545F4914F6CDD1DULL;

  auto makePacket = [&](int records, std::uint32_t status) {
    std::vector<std::uint8_t> pkt(kRdtRecordBytes * static_cast<std::size_t>(records));
    ++rdtSeq;
    for (int k = 0; k < records; ++k) {
      RdtRecord r;
      r.rdt_sequence = rdtSeq;
      r.ft_sequence = ++ftSeq;
      r.status = status;
      const Eigen::Matrix<double, 6, 1> w = source_(r.ft_sequence) - bias;
      for (int i = 0; i < 6; ++i) r.counts[i] = static_cast<std::int32_t>(std::lround(w[i] * (i < 3 ? cpf_ : cpt_)));
      encodeRecord(r, pkt.data() + kRdtRecordBytes * static_cast<std::size_t>(k));
    }
    return pkt;
  };
  auto sendTo = [&](const std::vector<std::uint8_t>& pkt) {
    ::sendto(fd_, pkt.data(), pkt.size(), 0, reinterpret_cast<sockaddr*>(&client), clientLen);
  };

  while (!stop_ && Clock::now() < deadline) {
    pollfd p{fd_, POLLIN, 0};
    const int waitMs = streaming ? 0 : 2;
    if (::poll(&p, 1, waitMs) > 0) {
      std::uint8_t buf[64];
      sockaddr_in from{};
      socklen_t fromLen = sizeof from;
      const ssize_t len = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &fromLen);
      std::uint16_t cmd = 0;
      std::uint32_t count = 0;
      if (len > 0 && decodeRequest(buf, static_cast<std::size_t>(len), cmd, count)) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          commands_.push_back(cmd);
        }
        client = from;
        clientLen = fromLen;
        if (cmd == static_cast<std::uint16_t>(RdtCommand::StartRealtime) ||
            cmd == static_cast<std::uint16_t>(RdtCommand::StartBuffered)) {
          streaming = true;
          buffered = cmd == static_cast<std::uint16_t>(RdtCommand::StartBuffered);
          remaining = count;
          bounded = count != 0;
          packetIndex = 0;
          held.clear();
        } else if (cmd == static_cast<std::uint16_t>(RdtCommand::Stop)) {
          streaming = false;
        } else if (cmd == static_cast<std::uint16_t>(RdtCommand::SetSoftwareBias)) {
          bias = source_(ftSeq);
        }
      }
      continue;
    }
    if (!streaming) continue;
    int records = buffered ? per_packet_ : 1;
    if (bounded) records = static_cast<int>(std::min<std::uint32_t>(remaining, static_cast<std::uint32_t>(records)));
    const int k = packetIndex++;
    if (k == faults_.stall_at) std::this_thread::sleep_for(std::chrono::duration<double>(faults_.stall_s));
    if (k == faults_.sequence_jump_at) rdtSeq += static_cast<std::uint32_t>(faults_.sequence_jump);
    if (k == faults_.malformed_at) sendTo(std::vector<std::uint8_t>(kRdtRecordBytes - 1, 0xAB));
    if (faults_.garbage_every > 0 && k > 0 && k % faults_.garbage_every == 0) {
      // Junk from a deterministic generator: a record-sized packet with a random sequence
      // number half of the time (it decodes), else a random length.
      const int j = k / faults_.garbage_every;
      std::vector<std::uint8_t> junk(j % 2 == 0 ? kRdtRecordBytes : 1 + static_cast<std::size_t>(junkState % 300));
      for (auto& b : junk) {
        junkState = junkState * 6364136223846793005ULL + 1442695040888963407ULL;
        b = static_cast<std::uint8_t>(junkState >> 56);
      }
      sendTo(junk);
    }
    const auto pkt = makePacket(records, k == faults_.status_at ? faults_.status_word : 0u);
    if (bounded) remaining -= static_cast<std::uint32_t>(records);
    const bool drop = faults_.drop_every > 0 && k > 0 && k % faults_.drop_every == 0;
    if (k == faults_.swap_at) {
      held = pkt;  // sent after the next one
    } else if (!drop) {
      sendTo(pkt);
      if (k == faults_.duplicate_at) sendTo(pkt);
      if (!held.empty()) {
        sendTo(held);
        held.clear();
      }
    }
    if (bounded && remaining == 0) {
      if (!held.empty()) sendTo(held), held.clear();
      streaming = false;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(period_s_));
  }
}

}  // namespace bioaware::devices
