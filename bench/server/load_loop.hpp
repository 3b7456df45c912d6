#pragma once
// The load generator of server_load: every connection of a level driven by one thread through
// epoll, each sending its next request as soon as the last response is read. One blocking
// thread per connection cost the client ~45 us of CPU per answer (context switches on 2 cores),
// CPU the server under test then lacked; this loop costs a few.
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace percept::bench {

struct LoadResult {
  std::size_t ok = 0, failed = 0;
  double seconds = 0;
  std::vector<double> latencies_ms;  // one per response, in the order they came
};

// The raw bytes of connection `c`'s `i`-th request, or nothing when it has no more to send.
using NextRequest = std::function<std::optional<std::string>(int c, std::size_t i)>;

// Opens `connections` keep-alive connections to 127.0.0.1:`port` and keeps one request in flight
// on each until `seconds` pass or `max_requests` were sent. A response counts as ok when its
// status is `ok_status`; a connection that fails (refused, reset, malformed response) counts
// one failure and stops.
LoadResult run_load(unsigned short port, int connections, double seconds, std::size_t max_requests,
                    int ok_status, const NextRequest& next);

// An HTTP/1.1 keep-alive request as bytes (Host, Content-Length, optional bearer token).
std::string http_request(const std::string& method, const std::string& target,
                         const std::string& body, const std::string& token);

}  // namespace percept::bench
