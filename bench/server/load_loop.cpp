#include "load_loop.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace percept::bench {
namespace {
using Clock = std::chrono::steady_clock;

int connect_loopback(unsigned short port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return fd;
}

// Writes all of `bytes`; a full socket buffer (rare: one small request in flight) is waited out.
bool send_all(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd, POLLOUT, 0};
      ::poll(&p, 1, 1000);
    } else {
      return false;
    }
  }
  return true;
}

// The status of the first complete response in `in` and its length, or 0 while incomplete;
// -1 when it is not a response this loop understands (no Content-Length).
int parse_response(const std::string& in, std::size_t& length) {
  const std::size_t end = in.find("\r\n\r\n");
  if (end == std::string::npos) return 0;
  if (in.compare(0, 5, "HTTP/") != 0 || in.size() < 12) return -1;
  const int status = std::atoi(in.c_str() + 9);
  std::size_t body = std::string::npos;
  for (std::size_t line = in.find("\r\n"); line < end; line = in.find("\r\n", line + 2)) {
    static const char name[] = "content-length:";
    const std::size_t n = sizeof name - 1;
    if (line + 2 + n > end) break;
    bool match = true;
    for (std::size_t k = 0; k < n && match; ++k)
      match = std::tolower(static_cast<unsigned char>(in[line + 2 + k])) == name[k];
    if (match) body = std::strtoull(in.c_str() + line + 2 + n, nullptr, 10);
  }
  if (body == std::string::npos) return -1;
  if (in.size() < end + 4 + body) return 0;
  length = end + 4 + body;
  return status;
}

struct Conn {
  int fd = -1;
  std::size_t next_index = 0;
  Clock::time_point sent_at;
  std::string in;
  bool waiting = false;  // a request is in flight
};

}  // namespace

std::string http_request(const std::string& method, const std::string& target,
                         const std::string& body, const std::string& token) {
  std::string r = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  if (!token.empty()) r += "Authorization: Bearer " + token + "\r\n";
  if (!body.empty()) r += "Content-Type: application/json\r\n";
  r += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  return r + body;
}

LoadResult run_load(unsigned short port, int connections, double seconds, std::size_t max_requests,
                    int ok_status, const NextRequest& next) {
  LoadResult result;
  const int epoll = ::epoll_create1(EPOLL_CLOEXEC);
  if (epoll < 0) throw std::runtime_error("epoll_create1 failed");
  std::vector<Conn> conns(static_cast<std::size_t>(connections));
  std::size_t issued = 0, open = 0;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);

  auto stop = [&](Conn& c) {
    ::epoll_ctl(epoll, EPOLL_CTL_DEL, c.fd, nullptr);
    ::close(c.fd);
    c.fd = -1;
    c.waiting = false;
    --open;
  };
  // Sends connection k's next request, or closes it when time or requests are used up.
  auto send_next = [&](std::size_t k) {
    Conn& c = conns[k];
    std::optional<std::string> request;
    if (Clock::now() < end && issued < max_requests)
      request = next(static_cast<int>(k), c.next_index);
    if (!request) return stop(c);
    ++issued;
    ++c.next_index;
    c.sent_at = Clock::now();
    c.waiting = true;
    if (!send_all(c.fd, *request)) {
      ++result.failed;
      stop(c);
    }
  };

  for (std::size_t k = 0; k < conns.size(); ++k) {
    conns[k].fd = connect_loopback(port);
    if (conns[k].fd < 0) {
      ++result.failed;
      continue;
    }
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = k;
    ::epoll_ctl(epoll, EPOLL_CTL_ADD, conns[k].fd, &ev);
    ++open;
  }
  for (std::size_t k = 0; k < conns.size(); ++k)
    if (conns[k].fd >= 0) send_next(k);

  std::vector<epoll_event> events(conns.size() + 1);
  char buffer[16384];
  while (open > 0) {
    // A server that stops answering ends the level 30 s after its end, every waiting request
    // counted as failed.
    const int n = ::epoll_wait(epoll, events.data(), static_cast<int>(events.size()), 30000);
    if (n == 0) {
      for (auto& c : conns)
        if (c.fd >= 0) {
          result.failed += c.waiting ? 1 : 0;
          stop(c);
        }
      break;
    }
    for (int e = 0; e < n; ++e) {
      const std::size_t k = events[e].data.u64;
      Conn& c = conns[k];
      if (c.fd < 0) continue;
      bool closed = false;
      for (;;) {
        const ssize_t got = ::recv(c.fd, buffer, sizeof buffer, 0);
        if (got > 0) {
          c.in.append(buffer, static_cast<std::size_t>(got));
          if (static_cast<std::size_t>(got) < sizeof buffer) break;
        } else if (got < 0 && (errno == EAGAIN || errno == EINTR)) {
          break;
        } else {
          closed = true;
          break;
        }
      }
      std::size_t length = 0;
      const int status = c.waiting ? parse_response(c.in, length) : -1;
      if (status > 0) {
        result.latencies_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - c.sent_at).count());
        (status == ok_status ? result.ok : result.failed)++;
        c.in.erase(0, length);
        c.waiting = false;
        if (closed)
          stop(c);
        else
          send_next(k);
      } else if (status < 0 || closed) {
        ++result.failed;
        stop(c);
      }
    }
  }
  ::close(epoll);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace percept::bench
