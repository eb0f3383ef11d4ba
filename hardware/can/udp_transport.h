// UdpTransport: CAN over UDP datagrams (framing in udp_framing.h) to one
// peer, for a drive emulator in another process. Binds to the loopback
// address unless told otherwise. The bus state is the one the peer last
// announced (an emulator can declare the bus off); a datagram that does not
// decode is counted and skipped. Not thread-safe; one per node.
#pragma once

#include <cstdint>
#include <string>

#include "kicker/hardware/can/can_transport.h"
#include "kicker/hardware/can/udp_framing.h"

namespace kicker {

struct UdpEndpoint {
  std::string bind_address = "127.0.0.1";  // IPv4 address to bind to
  std::uint16_t local_port = 0;            // 0: an ephemeral port (see local_port())
  std::string peer_address = "127.0.0.1";  // where frames are sent
  std::uint16_t peer_port = 0;
};

class UdpTransport final : public CanTransport {
 public:
  // opens and binds the socket; throws std::runtime_error naming the address
  UdpTransport(const UdpEndpoint& endpoint, const Clock& clock);
  ~UdpTransport() override;
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  SendStatus send(const CanFrame& frame, double deadline) override;
  CanEvent receive(double timeout) override;
  BusState bus_state() const override { return state_; }
  const Clock& clock() const override { return clock_; }

  // announces a bus state to the peer (what an emulator does on bus-off)
  SendStatus send_bus_state(BusState state, double deadline);
  std::uint16_t local_port() const { return local_port_; }
  void set_peer_port(std::uint16_t port) { peer_port_ = port; }
  std::uint64_t rejected() const { return rejected_; }    // undecodable datagrams
  std::uint64_t lost() const { return lost_; }            // gaps in the peer's sequence

 private:
  SendStatus send_datagram(const UdpDatagram& d, double deadline);
  bool wait(short events, double timeout) const;

  const Clock& clock_;
  int fd_ = -1;
  std::uint32_t peer_ip_ = 0;  // network byte order
  std::uint16_t peer_port_ = 0;
  std::uint16_t local_port_ = 0;
  std::uint32_t next_seq_ = 0;
  bool seen_peer_ = false;
  std::uint32_t expected_seq_ = 0;
  BusState state_ = BusState::Active;
  std::uint64_t rejected_ = 0, lost_ = 0;
};

}  // namespace kicker
