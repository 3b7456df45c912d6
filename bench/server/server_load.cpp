// Load test of `percept serve` on loopback (bounded in count and time): throughput and p50/p99
// latency of durable answer submissions and of static GETs at 1, 16, 64 and 256 connections,
// and the cost of one synchronous=FULL commit on this disk (what bounds the answers).
// Also the raw fsync rate of this disk (write + fdatasync of 4 KiB) and the server's CPU time
// per answer, so that runs on a shared machine can be compared.
//   server_load [--seconds S] [--levels 1,16,64,256] [--server-threads N] [--db STRING]
//               [--server PATH-TO-ANOTHER-PERCEPT]
#include <fcntl.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../tests/unit/server/study_client.hpp"
#include "../load_average.hpp"
#include "load_loop.hpp"

namespace {
using namespace percept::test;
namespace beast = boost::beast;
namespace bhttp = beast::http;
using Clock = std::chrono::steady_clock;

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

double fsync_commit_ms(const fs::path& dir) {
  sqlite3* db = nullptr;
  sqlite3_open((dir / "fsync.sqlite").c_str(), &db);
  sqlite3_exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; CREATE TABLE t(x)", nullptr,
               nullptr, nullptr);
  const int n = 300;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i)
    sqlite3_exec(db, "INSERT INTO t VALUES(1)", nullptr, nullptr, nullptr);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / n;
  sqlite3_close(db);
  return ms;
}

// Raw fsyncs per second: what bounds durable commits on this disk.
double raw_fsyncs_per_s(const fs::path& dir) {
  const int fd = ::open((dir / "fsync.raw").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  char block[4096] = {};
  const int n = 200;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    if (::pwrite(fd, block, sizeof block, 0) != static_cast<ssize_t>(sizeof block)) break;
    ::fdatasync(fd);
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  ::close(fd);
  return n / s;
}

double own_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3;
  std::string threads = "4";
  std::string db, server_exe;  // --server: another percept (a baseline build) on the same load
  std::vector<int> levels = {1, 16, 64, 256};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--server-threads") threads = argv[i + 1];
    if (a == "--db") db = argv[i + 1];
    if (a == "--server") server_exe = argv[i + 1];
    if (a == "--seconds") seconds = std::clamp(std::stod(argv[i + 1]), 0.2, 20.0);
    if (a == "--levels") {
      levels.clear();
      std::stringstream s(argv[i + 1]);
      for (std::string x; std::getline(s, x, ',');)
        levels.push_back(std::clamp(std::stoi(x), 1, 512));
    }
  }
  const fs::path work = temp_dir("bench");
  make_study(work / "study", "columns");
  ServerProcess server(
      work / "study", db.empty() ? (work / "db.sqlite").string() : db, work,
      {"--max-connections", "2048", "--threads", threads},
      server_exe.empty()
          ? std::vector<std::string>{}
          : std::vector<std::string>{"/bin/sh", "-c", "shift; exec \"$0\" \"$@\"", server_exe});
  const unsigned short port = server.port;
  nlohmann::json report = {{"fsync_commit_ms", fsync_commit_ms(work)},
                           {"raw_fsyncs_per_s", raw_fsyncs_per_s(work)},
                           {"levels", nlohmann::json::array()}};
  report["load_average_at_start"] = percept::bench::load_average();
  std::printf("load average %s; raw fsync: %.0f/s; one synchronous=FULL SQLite commit: %.2f ms\n",
              report["load_average_at_start"].get<std::string>().c_str(),
              report["raw_fsyncs_per_s"].get<double>(), report["fsync_commit_ms"].get<double>());

  for (int c : levels) {
    // Durable answers: each connection walks through fresh participants' four tasks in order.
    // Sessions are made before the timed part (they are writes too, but not what is measured).
    const std::size_t max_answers = 200000;
    const std::size_t per_conn =
        std::max<std::size_t>(8, static_cast<std::size_t>(5000 * seconds / c) + 4);
    std::vector<std::vector<std::string>> pools(c);  // per connection: its requests' bytes
    {
      std::vector<std::thread> makers;
      for (int k = 0; k < std::min(c, 16); ++k)
        makers.emplace_back([&, k] {
          for (int j = k; j < c; j += std::min(c, 16))
            for (std::size_t s = 0; s < (per_conn + 3) / 4; ++s) {
              const Session session = start_session(port);
              int n = 0;
              for (const auto& task : session.state["tasks"])
                pools[j].push_back(percept::bench::http_request(
                    "POST", "/api/answer",
                    valid_answer(task, "bench-" + std::to_string(c) + "-" + std::to_string(j) +
                                           "-" + std::to_string(s) + "-" + std::to_string(n++))
                        .dump(),
                    session.token));
            }
        });
      for (auto& t : makers) t.join();
    }
    // On stderr, so that a profiler can be attached to the server for the timed part only.
    std::fprintf(stderr, "timing answers at %d connections (server pid %d)\n", c,
                 static_cast<int>(server.pid()));
    const double server_cpu0 = server.cpu_seconds(), client_cpu0 = own_cpu_seconds();
    auto answers =
        percept::bench::run_load(port, c, seconds, max_answers, 200,
                                 [&](int j, std::size_t i) -> std::optional<std::string> {
                                   if (i >= pools[j].size())
                                     return std::nullopt;  // pool used up: stop, never resend
                                   return pools[j][i];
                                 });
    const double server_cpu = server.cpu_seconds() - server_cpu0,
                 client_cpu = own_cpu_seconds() - client_cpu0;
    const std::string get = percept::bench::http_request("GET", "/style.css", "", "");
    auto gets = percept::bench::run_load(port, c, seconds, 400000, 200,
                                         [&](int, std::size_t) { return get; });
    nlohmann::json level = {
        {"connections", c},
        {"answers_per_s", answers.ok / answers.seconds},
        {"answers_ok", answers.ok},
        {"answers_failed", answers.failed},
        {"answer_p50_ms", percentile(answers.latencies_ms, 0.50)},
        {"answer_p99_ms", percentile(answers.latencies_ms, 0.99)},
        {"answer_max_ms", percentile(answers.latencies_ms, 1.0)},
        {"answers_per_raw_fsync",
         answers.ok / answers.seconds / report["raw_fsyncs_per_s"].get<double>()},
        {"server_cpu_us_per_answer", 1e6 * server_cpu / std::max<std::size_t>(1, answers.ok)},
        {"client_cpu_us_per_answer", 1e6 * client_cpu / std::max<std::size_t>(1, answers.ok)},
        {"gets_per_s", gets.ok / gets.seconds},
        {"gets_failed", gets.failed},
        {"get_p50_ms", percentile(gets.latencies_ms, 0.50)},
        {"get_p99_ms", percentile(gets.latencies_ms, 0.99)}};
    std::printf(
        "%4d conn: %7.0f answers/s (p50 %6.2f ms, p99 %7.2f ms, max %7.2f ms, %zu failed, "
        "%.1f per raw fsync, server %.0f us CPU/answer, client %.0f)  %8.0f GET/s (p50 "
        "%5.2f ms, p99 %6.2f ms)\n",
        c, level["answers_per_s"].get<double>(), level["answer_p50_ms"].get<double>(),
        level["answer_p99_ms"].get<double>(), level["answer_max_ms"].get<double>(), answers.failed,
        level["answers_per_raw_fsync"].get<double>(),
        level["server_cpu_us_per_answer"].get<double>(),
        level["client_cpu_us_per_answer"].get<double>(), level["gets_per_s"].get<double>(),
        level["get_p50_ms"].get<double>(), level["get_p99_ms"].get<double>());
    std::fflush(stdout);
    report["levels"].push_back(level);
  }
  server.stop(SIGTERM);
  report["load_average_at_end"] = percept::bench::load_average();
  std::printf("load average at the end %s\n",
              report["load_average_at_end"].get<std::string>().c_str());
  std::cout << report.dump(2) << std::endl;
  fs::remove_all(work);
}
