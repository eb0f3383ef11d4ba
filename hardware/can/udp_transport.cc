#include "kicker/hardware/can/udp_transport.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace kicker {

namespace {

std::uint32_t parse_ipv4(const std::string& text, const char* what) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1)
    throw std::runtime_error(std::string("UdpTransport: ") + what + " '" + text + "' is not an IPv4 address");
  return a.s_addr;
}

int to_poll_ms(double seconds) {
  if (!(seconds > 0)) return 0;
  return static_cast<int>(std::min(std::ceil(seconds * 1000.0), 3.6e6));
}

}  // namespace

UdpTransport::UdpTransport(const UdpEndpoint& ep, const Clock& clock) : clock_(clock) {
  std::uint32_t bind_ip = parse_ipv4(ep.bind_address, "bind address");
  peer_ip_ = parse_ipv4(ep.peer_address, "peer address");
  peer_port_ = ep.peer_port;
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("UdpTransport: socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = bind_ip;
  a.sin_port = htons(ep.local_port);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    int err = errno;
    ::close(fd_);
    throw std::runtime_error("UdpTransport: bind " + ep.bind_address + ":" + std::to_string(ep.local_port) +
                             ": " + std::strerror(err));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  local_port_ = ntohs(a.sin_port);
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpTransport::wait(short events, double timeout) const {
  pollfd p{fd_, events, 0};
  int ms = clock_.real_time() ? to_poll_ms(timeout) : 0;
  int r;
  do {
    r = ::poll(&p, 1, ms);
  } while (r < 0 && errno == EINTR);
  return r > 0;
}

SendStatus UdpTransport::send_datagram(const UdpDatagram& d, double deadline) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = peer_ip_;
  to.sin_port = htons(peer_port_);
  for (;;) {
    ssize_t n = ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    if (n == static_cast<ssize_t>(d.size())) {
      ++next_seq_;
      return SendStatus::Sent;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
      double left = deadline - clock_.now();
      if (left <= 0 || !wait(POLLOUT, left)) return SendStatus::Timeout;
      continue;
    }
    // ECONNREFUSED (no peer yet) and the like: the datagram is lost, as a
    // frame on a bus without listeners would be
    if (n < 0 && errno == ECONNREFUSED) {
      ++next_seq_;
      return SendStatus::Sent;
    }
    return SendStatus::Error;
  }
}

SendStatus UdpTransport::send(const CanFrame& frame, double deadline) {
  if (!frame.valid()) return SendStatus::Invalid;
  if (state_ == BusState::BusOff) return SendStatus::BusOff;
  return send_datagram(encode_udp_frame(frame, next_seq_), deadline);
}

SendStatus UdpTransport::send_bus_state(BusState state, double deadline) {
  return send_datagram(encode_udp_bus_state(state, next_seq_), deadline);
}

CanEvent UdpTransport::receive(double timeout) {
  const double until = clock_.now() + std::max(0.0, timeout);
  for (;;) {
    std::uint8_t buf[64];
    ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) return {};
      double left = until - clock_.now();
      if (left <= 0 || !wait(POLLIN, left)) return {};
      continue;
    }
    auto m = decode_udp(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
    if (!m) {
      ++rejected_;
      continue;
    }
    if (seen_peer_ && m->sequence > expected_seq_) lost_ += m->sequence - expected_seq_;
    seen_peer_ = true;
    expected_seq_ = m->sequence + 1;
    CanEvent e;
    if (m->type == UdpMessage::Type::BusState) {
      if (m->state == state_) continue;
      state_ = m->state;
      e.kind = CanEvent::Kind::BusState;
      e.state = state_;
      return e;
    }
    e.kind = CanEvent::Kind::Frame;
    e.frame = m->frame;
    e.frame.timestamp = clock_.now();
    return e;
  }
}

}  // namespace kicker
