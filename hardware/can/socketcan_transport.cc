#include "kicker/hardware/can/socketcan_transport.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace kicker {

namespace {

std::string socket_failure(int err) {
  std::string why = std::string("SocketCAN unavailable: socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: ") +
                    std::strerror(err);
  if (err == EAFNOSUPPORT)
    why += " (this kernel has no CAN support; load the can and can_raw modules, "
           "or use the in-process or UDP transport)";
  return why;
}

int to_poll_ms(double seconds) {
  if (!(seconds > 0)) return 0;
  return static_cast<int>(std::min(std::ceil(seconds * 1000.0), 3.6e6));
}

}  // namespace

BusState bus_state_after_error_frame(BusState current, std::uint32_t can_id, const std::uint8_t (&data)[8]) {
  if (!(can_id & CAN_ERR_FLAG)) return current;
  if (can_id & CAN_ERR_BUSOFF) return BusState::BusOff;
  if (can_id & CAN_ERR_RESTARTED) return BusState::Active;
  if (can_id & CAN_ERR_CRTL) {
    const std::uint8_t c = data[1];
    if (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) return BusState::Passive;
    if (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) return BusState::Warning;
    if (c & CAN_ERR_CRTL_ACTIVE) return BusState::Active;
  }
  return current;
}

std::optional<std::string> SocketCanTransport::unavailable_reason() {
  int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return socket_failure(errno);
  ::close(fd);
  return std::nullopt;
}

SocketCanTransport::SocketCanTransport(const std::string& interface, const std::vector<CanFilter>& filters,
                                       const Clock& clock)
    : clock_(clock) {
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) throw CanUnavailable(socket_failure(errno) + " [interface " + interface + "]");
  auto fail = [&](const std::string& what) {
    int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw CanUnavailable("SocketCAN " + interface + ": " + what + ": " + std::strerror(err));
  };

  // receive filters; an empty list keeps the kernel default (everything)
  if (!filters.empty()) {
    std::vector<can_filter> f;
    for (const CanFilter& x : filters) {
      can_filter k{};
      k.can_id = x.id | (x.extended ? CAN_EFF_FLAG : 0);
      k.can_mask = x.mask | CAN_EFF_FLAG;  // also match the id format
      f.push_back(k);
    }
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, f.data(),
                     static_cast<socklen_t>(f.size() * sizeof(can_filter))) != 0)
      fail("setsockopt(CAN_RAW_FILTER)");
  }
  // error frames for bus-off, restarts and controller state changes
  can_err_mask_t err_mask = CAN_ERR_BUSOFF | CAN_ERR_RESTARTED | CAN_ERR_CRTL;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0)
    fail("setsockopt(CAN_RAW_ERR_FILTER)");

  unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) fail("no such interface");
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) fail("bind");
}

SocketCanTransport::~SocketCanTransport() {
  if (fd_ >= 0) ::close(fd_);
}

CanFrame frame_from_socketcan(std::uint32_t can_id, std::uint8_t len, const std::uint8_t (&data)[8]) {
  CanFrame f;
  f.extended = (can_id & CAN_EFF_FLAG) != 0;
  f.rtr = (can_id & CAN_RTR_FLAG) != 0;
  f.id = can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.length = std::min<std::uint8_t>(len, 8);
  if (!f.rtr) std::memcpy(f.data.data(), data, f.length);
  return f;
}

SendStatus SocketCanTransport::send(const CanFrame& frame, double deadline) {
  if (!frame.valid()) return SendStatus::Invalid;
  if (state_ == BusState::BusOff) return SendStatus::BusOff;
  can_frame k{};
  k.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0u) | (frame.rtr ? CAN_RTR_FLAG : 0u);
  k.len = frame.length;
  std::memcpy(k.data, frame.data.data(), 8);
  for (;;) {
    ssize_t n = ::write(fd_, &k, sizeof k);
    if (n == static_cast<ssize_t>(sizeof k)) return SendStatus::Sent;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == ENOBUFS)) {
      // the interface's transmit queue is full: wait for room until the deadline
      double left = deadline - clock_.now();
      if (left <= 0) return SendStatus::Timeout;
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, clock_.real_time() ? to_poll_ms(left) : 0) <= 0) return SendStatus::Timeout;
      continue;
    }
    if (n < 0 && errno == ENETDOWN) return SendStatus::BusOff;
    return SendStatus::Error;
  }
}

CanEvent SocketCanTransport::receive(double timeout) {
  const double until = clock_.now() + std::max(0.0, timeout);
  for (;;) {
    can_frame k{};
    ssize_t n = ::read(fd_, &k, sizeof k);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN) return {};
      double left = until - clock_.now();
      pollfd p{fd_, POLLIN, 0};
      if (left <= 0 || ::poll(&p, 1, clock_.real_time() ? to_poll_ms(left) : 0) <= 0) return {};
      continue;
    }
    if (n != static_cast<ssize_t>(sizeof k)) continue;
    if (k.can_id & CAN_ERR_FLAG) {
      std::uint8_t d[8];
      std::memcpy(d, k.data, 8);
      BusState s = bus_state_after_error_frame(state_, k.can_id, d);
      if (s == state_) continue;
      state_ = s;
      CanEvent e;
      e.kind = CanEvent::Kind::BusState;
      e.state = s;
      return e;
    }
    CanEvent e;
    e.kind = CanEvent::Kind::Frame;
    std::uint8_t d[8];
    std::memcpy(d, k.data, 8);
    e.frame = frame_from_socketcan(k.can_id, k.len, d);
    e.frame.timestamp = clock_.now();
    return e;
  }
}

}  // namespace kicker
